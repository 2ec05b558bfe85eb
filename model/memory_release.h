#pragma once
// Long training runs in one process. The nasgrasp binary links jemalloc and tells it never to
// return freed pages (app/main.cc: page faults made training steps several times slower), and
// with that setting a model II training run grew by ~0.6 GB a minute (3 GB to 15 GB in 17 min,
// 12 epochs at 224 px): freed activation buffers were kept but not reused. Letting jemalloc
// return them on a timer (1 s or 30 s decay) bounded the memory but made steps 5-6x slower.
// The trainer returns them every 16 steps and after each validation, at the price of one step's
// page faults each time. Once an epoch is not enough on a 5,000-scene set:
// ~0.24 GB kept per step, 246 steps an epoch, and the run was killed for memory at step 73 on
// the 24 GB machine (its data alone takes 7 GB).

namespace nasgrasp {

/// Hands all freed-but-kept pages of every jemalloc arena back to the OS. A no-op when jemalloc
/// is not the allocator (tests, other binaries).
void ReleaseFreedMemory();

}  // namespace nasgrasp
