// Read by jemalloc (linked into the binary) at start-up.
// - Never return freed pages to the OS: a GG-CNN training step took 12 s with glibc's allocator,
//   2 s with this.
// - Back its memory with transparent huge pages (the kernel here gives them on madvise only): a
//   model II training step on sim_v10 at one thread, 0.53 -> 0.74 steps/s, page faults
//   2.48 M -> 65 K over the same 24 steps and validation, the same loss.
// Compiled into every executable that trains (nasgrasp, bench/trainer_bench), so they measure the
// same thing.
extern "C" const char* malloc_conf;
const char* malloc_conf = "dirty_decay_ms:-1,muzzy_decay_ms:-1,thp:always,metadata_thp:always";
