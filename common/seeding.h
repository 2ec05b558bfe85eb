#pragma once
// Per-item random streams: every scene, trial, pose draw, search candidate or training epoch draws
// from its own generator, seeded from (run seed, item index, salt), so results never depend on
// which worker ran which item. The one seed mixer of the project.

#include <cstdint>

namespace nasgrasp {

/// SplitMix64 of the pair: well-mixed, and different streams for neighbouring indices.
inline std::uint64_t ItemSeed(std::uint64_t seed, std::uint64_t index, std::uint64_t salt = 0) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + index * 0xBF58476D1CE4E5B9ULL + salt + 0x94D049BB133111EBULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

}  // namespace nasgrasp
