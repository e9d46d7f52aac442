#pragma once
// Counter-based heading noise: the draw of aircraft i at step n depends only on
// (seed, i, n), so results never depend on aircraft order or thread count, and the
// numbers are the same on every platform (std::normal_distribution is not).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "batch_math.h"
#include "normal_tables.h"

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

// A standard normal deviate for draw `counter` of a stream, by the 256-layer
// ziggurat (core/normal_tables.h): one 64-bit word and one multiply for 98.8 % of
// draws, exp or log only in the wedges and the tail. A rejected attempt takes the
// next word of the draw, splitmix64(first + attempt), so the draw stays a function
// of (key, counter) alone.
inline double standard_normal(std::uint64_t key, std::uint64_t counter) {
  using namespace normal_tables;
  const std::uint64_t first = splitmix64(key ^ counter);
  std::uint64_t attempt = 0;
  auto next_word = [&] { return splitmix64(first + ++attempt); };
  for (std::uint64_t bits = first;; bits = next_word()) {
    const std::size_t layer = bits & 0xff;
    const double sign = (bits & 0x100) != 0 ? -1.0 : 1.0;
    const double x = static_cast<double>(bits >> 11) * 0x1p-53 * kWidth[layer];  // [0, X)
    if (x < kWidth[layer + 1]) return sign * x;  // inside the layer's rectangle
    if (layer == 0) {  // the tail beyond R (Marsaglia 1964)
      double a = 0.0, b = 0.0;
      do {
        a = -portable_log(unit_uniform(next_word())) / kTailStart;
        b = -portable_log(unit_uniform(next_word()));
      } while (b + b < a * a);
      return sign * (kTailStart + a);
    }
    const double y = kDensity[layer] +
                     unit_uniform(next_word()) * (kDensity[layer + 1] - kDensity[layer]);
    if (y < portable_exp(-0.5 * x * x)) return sign * x;  // under the curve in the wedge
  }
}

}  // namespace sidestep
