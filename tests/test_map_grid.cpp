// The axes of `sidestep map` and their coordinate keys.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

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
  for (const char* bad : {"k1=1:2", "k1=a:2:3", "k1=1:2:1", "k1=1:1:4", "=1:2:3", "k1=1:2:3:4",
                          "k1=:2:3", "k 1=1:2:3", "k1=1:2:-3", "k1=1:2:+3", "k1=1:inf:3"}) {
    parse_grid_axis(bad, error);
    EXPECT_NE(error, "") << bad;
    EXPECT_NE(error.find(bad), std::string::npos) << error;
  }
}

// atoi once made 4294967298 a count of 2; counts beyond a long long are errors too.
TEST(MapGrid, HugeCountsAreErrorsNotWrappedAround) {
  std::string error;
  for (const char* big : {"opinion.k1=1:2:4294967298", "opinion.k1=1:2:1001",
                          "opinion.k1=1:2:99999999999999999999999"}) {
    parse_grid_axis(big, error);
    EXPECT_THAT(error, ::testing::HasSubstr("COUNT must be 2 to 1000")) << big;
  }
  EXPECT_EQ(parse_grid_axis("opinion.k1=1:2:1000", error).count, 1000);
  EXPECT_EQ(error, "");
}

// The numbers are read from strings the parser owns (it once kept a pointer into a
// temporary: ASan's stack-use-after-scope on every `sidestep map`).
TEST(MapGrid, ReadsEveryPartOfTheText) {
  std::string error;
  const GridAxis a = parse_grid_axis("aircraft.1.target_x=-4.5:2.5e1:29", error);
  ASSERT_EQ(error, "");
  EXPECT_EQ(a.key, "aircraft.1.target_x");
  EXPECT_EQ(a.from, -4.5);
  EXPECT_EQ(a.to, 25.0);
  EXPECT_EQ(a.count, 29);
}

TEST(MapGrid, TwoAxesOnOneKeyAreTheSame) {
  EXPECT_TRUE(same_axis_key("opinion.k1", "opinion.k1"));
  EXPECT_TRUE(same_axis_key("aircraft.1.start_x", "aircraft.01.start_x"));
  EXPECT_FALSE(same_axis_key("aircraft.1.start_x", "aircraft.1.start_y"));
  EXPECT_FALSE(same_axis_key("opinion.k1", "opinion.k2"));
}

// The command refuses these before any work, with exit code 2 and the reason.
TEST(MapGrid, TheMapCommandRefusesBadAxes) {
  const std::string map = std::string(SIDESTEP_BIN) + "/sidestep map " + SIDESTEP_SCENARIOS +
                          "/blocking.toml --csv /dev/null ";
  const auto run = [](const std::string& command) {
    const std::string err = ::testing::TempDir() + "map_err.txt";
    const int status = std::system((command + " 2>" + err).c_str());
    std::ifstream in(err);
    std::stringstream text;
    text << in.rdbuf();
    return std::make_pair(WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str());
  };
  const auto same = run(map + "--x opinion.k1=1:2:3 --y opinion.k1=0.5:1:3");
  EXPECT_EQ(same.first, 2);
  EXPECT_THAT(same.second, ::testing::HasSubstr("--x and --y both vary opinion.k1"));
  const auto huge = run(map + "--x opinion.k1=1:2:4294967298 --y opinion.k2=0.1:0.2:2");
  EXPECT_EQ(huge.first, 2);
  EXPECT_THAT(huge.second, ::testing::HasSubstr("--x 'opinion.k1=1:2:4294967298': COUNT must be 2 to 1000"));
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
