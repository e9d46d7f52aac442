// The axes of `sidestep map` and their coordinate keys.
#include <gtest/gtest.h>

#include "core/map_grid.h"

namespace sidestep {
namespace {

TEST(MapGrid, ParsesAnAxis) {
  std::string error;
  const GridAxis a = parse_grid_axis("opinion.k1=0.5:4:8", error);
  ASSERT_EQ(error, "");
  EXPECT_EQ(a.key, "opinion.k1");
  EXPECT_EQ(a.count, 8);
  EXPECT_DOUBLE_EQ(a.value(0), 0.5);
  EXPECT_DOUBLE_EQ(a.value(7), 4.0);
  EXPECT_DOUBLE_EQ(a.spacing(), 0.5);
}

TEST(MapGrid, RejectsBadAxes) {
  std::string error;
  for (const char* bad : {"k1=1:2", "k1=a:2:3", "k1=1:2:1", "k1=1:1:4", "=1:2:3"}) {
    parse_grid_axis(bad, error);
    EXPECT_NE(error, "") << bad;
    EXPECT_NE(error.find(bad), std::string::npos) << error;
  }
}

TEST(MapGrid, SetsCoordinatesByKey) {
  Scenario s = default_scenario();
  s.aircraft.resize(2);
  EXPECT_TRUE(is_coordinate_key("aircraft.1.target_y"));
  EXPECT_FALSE(is_coordinate_key("opinion.k1"));
  EXPECT_EQ(set_coordinate(s, "aircraft.1.target_y", 7.5), "");
  EXPECT_DOUBLE_EQ(s.aircraft[1].target[1], 7.5);
  EXPECT_EQ(set_coordinate(s, "aircraft.0.start_x", -3.0), "");
  EXPECT_DOUBLE_EQ(s.aircraft[0].start[0], -3.0);
  EXPECT_NE(set_coordinate(s, "aircraft.5.start_x", 1.0).find("no such aircraft"), std::string::npos);
}

}  // namespace
}  // namespace sidestep
