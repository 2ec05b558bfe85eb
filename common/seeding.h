#pragma once
// Per-item random streams: every scene, trial, pose draw, search candidate or training epoch draws
// from its own generator, seeded from (run seed, item index, salt), so results never depend on
// which worker ran which item. The one seed mixer of the project.

#include <cstdint>

namespace nasgrasp {

/// SplitMix64's finalizer (Steele, Lea and Flood 2014): every input bit reaches every output bit.
inline std::uint64_t SplitMix64Mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// The SplitMix64 generator: 64 random bits a call from `*state`, which it advances.
inline std::uint64_t SplitMix64Next(std::uint64_t* state) { return SplitMix64Mix(*state += 0x9E3779B97F4A7C15ULL); }

/// SplitMix64 of the pair: well-mixed, and different streams for neighbouring indices.
inline std::uint64_t ItemSeed(std::uint64_t seed, std::uint64_t index, std::uint64_t salt = 0) {
  return SplitMix64Mix(seed * 0x9E3779B97F4A7C15ULL + index * 0xBF58476D1CE4E5B9ULL + salt + 0x94D049BB133111EBULL);
}

}  // namespace nasgrasp
