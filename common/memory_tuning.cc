#include "common/memory_tuning.h"

#include <malloc.h>

namespace nasgrasp {

void KeepFreedMemory() {
  mallopt(M_MMAP_THRESHOLD, 64 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace nasgrasp
