#include "model/memory_release.h"

#include <cstddef>
#include <string>

// jemalloc's control interface; weak, so the library links (and this is a no-op) without it.
extern "C" int mallctl(const char* name, void* oldp, std::size_t* oldlenp, void* newp, std::size_t newlen)
    __attribute__((weak));

namespace nasgrasp {

void ReleaseFreedMemory() {
  if (mallctl == nullptr) return;
  constexpr unsigned kAllArenas = 4096;  // MALLCTL_ARENAS_ALL
  const std::string name = "arena." + std::to_string(kAllArenas) + ".purge";
  mallctl(name.c_str(), nullptr, nullptr, nullptr, 0);
}

}  // namespace nasgrasp
