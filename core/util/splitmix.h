#pragma once
// splitmix64: a random stream that is the same on every machine and standard library (std::mt19937 is, but the
// std::uniform_*_distribution over it are not), for the deterministic draws of synthetic noise and shuffles.

#include <cstddef>
#include <cstdint>

namespace ogsgg {

/** The next number of the stream whose state is `state` (advanced). */
inline uint64_t splitmix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/** A number in [0, 1) from the stream. */
inline double splitmixUnit(uint64_t& state) { return static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53; }

}  // namespace ogsgg
