#include "common/source_root.h"

#include <cstdlib>

namespace nasgrasp {

std::string SourceRoot() {
  const char* env = std::getenv("NASGRASP_ROOT");
  if (env != nullptr && *env != '\0') return env;
  return NASGRASP_SOURCE_ROOT_DEFAULT;
}

std::string DataPath(const std::string& relative) { return SourceRoot() + "/" + relative; }

}  // namespace nasgrasp
