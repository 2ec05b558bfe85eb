#pragma once
// Long training runs in one process. The nasgrasp binary links jemalloc and tells it never to
// return freed pages (app/main.cc: page faults made training steps several times slower), and
// with that setting a model II training run grew by ~0.6 GB a minute (3 GB to 15 GB in 17 min,
// 12 epochs at 224 px): freed activation buffers were kept but not reused. Letting jemalloc
// return them on a timer (1 s or 30 s decay) bounded the memory but made steps 5-6x slower.
// Returning them once an epoch bounds the growth to one epoch's worth at the price of one step's
// page faults.

namespace nasgrasp {

/// Hands all freed-but-kept pages of every jemalloc arena back to the OS. A no-op when jemalloc
/// is not the allocator (tests, other binaries).
void ReleaseFreedMemory();

}  // namespace nasgrasp
