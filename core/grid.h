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

}  // namespace sidestep
