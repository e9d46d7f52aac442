#pragma once
// Counter-based heading noise: the draw of aircraft i at step n depends only on
// (seed, i, n), so results never depend on aircraft order or thread count, and the
// numbers are the same on every platform (std::normal_distribution is not).
#include <cmath>
#include <cstdint>

#include "angles.h"

namespace sidestep {

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Uniform in (0, 1], from the top 53 bits.
inline double unit_uniform(std::uint64_t bits) {
  return (static_cast<double>(bits >> 11) + 1.0) * (1.0 / 9007199254740992.0);
}

// The key of one stream (an aircraft) under a seed.
inline std::uint64_t stream_key(std::uint64_t seed, std::uint64_t stream) {
  return splitmix64(splitmix64(seed) ^ splitmix64(stream + 0x632be59bd9b4e019ULL));
}

// A standard normal deviate for draw `counter` of a stream, by Box-Muller.
inline double standard_normal(std::uint64_t key, std::uint64_t counter) {
  const std::uint64_t a = splitmix64(key ^ (2 * counter));
  const std::uint64_t b = splitmix64(key ^ (2 * counter + 1));
  return std::sqrt(-2.0 * std::log(unit_uniform(a))) * std::cos(2.0 * kPi * unit_uniform(b));
}

}  // namespace sidestep
