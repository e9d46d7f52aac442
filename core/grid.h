#pragma once
// Square cells over the plane, and one key per cell for hash maps and sorted lists:
// the broad phase's tiles, the crowd generator's spacing grid and the check for
// starts closer than the radius.
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sidestep {

// The cell of coordinate v (m) for cells of `size` (m): floor(v / size), clamped to
// +-1e9 so that far-out coordinates share an edge cell (and the conversion cannot
// overflow); NaN goes to cell 0.
inline long grid_cell(double v, double size) {
  const double c = std::floor(v / size);
  return c == c ? static_cast<long>(std::clamp(c, -1e9, 1e9)) : 0;
}

// A distinct key for every cell (cx, cy) that grid_cell returns: cx in the high 32
// bits, cy in the low 32.
inline std::uint64_t grid_key(long cx, long cy) {
  return (static_cast<std::uint64_t>(cx) << 32) ^ (static_cast<std::uint64_t>(cy) & 0xffffffffULL);
}

// Interleaved bits of (x, y)'s cell on a 65536 x 65536 grid over the box [lower,
// upper] (m): points near in space get near keys (the crowd generator's numbering and
// the order large scenarios are stepped in, core/aircraft_order.h). Outside the box and
// NaN go to its edge cells.
inline std::uint64_t z_order(double x, double y, double lower_x, double lower_y, double upper_x,
                             double upper_y) {
  auto cell = [](double v, double lo, double hi) {
    const double t = hi > lo ? (v - lo) / (hi - lo) : 0.0;
    return static_cast<std::uint64_t>((t >= 0.0 ? std::min(t, 1.0) : 0.0) * 65535.0);  // NaN: 0
  };
  const std::uint64_t cx = cell(x, lower_x, upper_x), cy = cell(y, lower_y, upper_y);
  std::uint64_t key = 0;
  for (int bit = 0; bit < 16; ++bit)
    key |= ((cx >> bit) & 1u) << (2 * bit) | ((cy >> bit) & 1u) << (2 * bit + 1);
  return key;
}

}  // namespace sidestep
