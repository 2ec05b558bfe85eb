#pragma once
// On these virtual machines first-touch page faults are very expensive and glibc hands large
// freed buffers back to the OS, so every frame or forward pass would pay them again.

namespace nasgrasp {

/// Tells glibc to serve buffers up to 64 MiB from the heap and never to trim it. Call once at
/// program start (the CLI and the benchmarks do).
void KeepFreedMemory();

}  // namespace nasgrasp
