// core/grid.h: cells and their keys, shared by the broad phase, the crowd generator
// and the check for close starts.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/grid.h"

namespace sidestep {
namespace {

TEST(Grid, CellsAreFloorsClampedAndNaNIsCellZero) {
  EXPECT_EQ(grid_cell(0.0, 2.0), 0);
  EXPECT_EQ(grid_cell(1.999, 2.0), 0);
  EXPECT_EQ(grid_cell(2.0, 2.0), 1);
  EXPECT_EQ(grid_cell(-0.001, 2.0), -1);
  EXPECT_EQ(grid_cell(1e300, 1.0), 1000000000L);
  EXPECT_EQ(grid_cell(-1e300, 1.0), -1000000000L);
  EXPECT_EQ(grid_cell(std::nan(""), 1.0), 0);
}

TEST(Grid, KeysOfDistinctCellsDiffer) {
  std::set<std::uint64_t> keys;
  const long edge = 1000000000L;
  const long values[] = {-edge - 1, -edge, -2, -1, 0, 1, 2, edge, edge + 1};
  for (long cx : values)
    for (long cy : values) keys.insert(grid_key(cx, cy));
  EXPECT_EQ(keys.size(), std::size(values) * std::size(values));
}

}  // namespace
}  // namespace sidestep
