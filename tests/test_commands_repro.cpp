// The sweep, merge, map and bifurcation commands end to end: outputs and exit codes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace {

namespace fs = std::filesystem;
const std::string kBin = std::string(SIDESTEP_BIN) + "/sidestep";
const std::string kScenarios = SIDESTEP_SCENARIOS;

int exit_code(const std::string& args) {
  const int status = std::system((kBin + " " + args + " >/dev/null 2>&1").c_str());
  return WEXITSTATUS(status);
}

fs::path temp(const std::string& name) {
  std::ostringstream n;
  n << "sidestep-" << ::getpid() << "-" << name;
  return fs::temp_directory_path() / n.str();
}

TEST(ReproCommands, BifurcationFindsCriticalAttentionForSetGains) {
  const fs::path json = temp("bif.json");
  ASSERT_EQ(exit_code("bifurcation --set opinion.damping=2 --set opinion.other_weight=3 --json " +
                      json.string()),
            0);
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_NEAR(j["critical_attention"].get<double>(), 2.0 / (1.0 + 3.0), 1e-9);
  ASSERT_GE(j["branches"].size(), 3u);
  int stable = 0;
  for (const auto& b : j["branches"]) stable += b["stable"].get<bool>();
  EXPECT_GE(stable, 3);  // z = 0 below u*, and the two agreeing branches above
  fs::remove(json);
}

TEST(ReproCommands, BadInputExitsTwo) {
  EXPECT_EQ(exit_code("bifurcation --set model.radius=2 --json -"), 2);
  EXPECT_EQ(exit_code("bifurcation --set opinion.damping=-1 --json -"), 2);
  EXPECT_EQ(exit_code("sweep /no/such/spec.toml --runs 2"), 2);
  EXPECT_EQ(exit_code("sweep " + kScenarios + "/sweep-paper.toml --runs 2 --shard 5/4"), 2);
  EXPECT_EQ(exit_code("sweep " + kScenarios + "/blocking.toml --runs 2"), 2);  // no [sweep]
  EXPECT_EQ(exit_code("merge /no/such.csv"), 2);
  EXPECT_EQ(exit_code("map " + kScenarios + "/blocking.toml --x opinion.k1=1:2 --y opinion.k2=1:2:2 --csv -"), 2);
  EXPECT_EQ(exit_code("map " + kScenarios + "/blocking.toml --x opinion.nope=1:2:2 --y opinion.k2=0.1:0.2:2 --csv /dev/null"), 2);
  EXPECT_EQ(exit_code("reproduce"), 2);
}

TEST(ReproCommands, MapWritesOneRowPerCell) {
  const fs::path csv = temp("map.csv");
  ASSERT_EQ(exit_code("map " + kScenarios + "/blocking.toml --x aircraft.1.target_x=8:16:3 "
                      "--y aircraft.1.target_y=0:8:2 --threads 2 --csv " + csv.string()),
            0);
  std::ifstream in(csv);
  std::string line;
  int rows = 0;
  std::getline(in, line);
  EXPECT_THAT(line, ::testing::StartsWith("ix,iy,aircraft.1.target_x,aircraft.1.target_y,blocking"));
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 6);
  fs::remove(csv);
}

}  // namespace

namespace {

TEST(ReproCommands, QuickReproductionWritesTheReportAndFigures) {
  const fs::path dir = temp("repro");
  ASSERT_EQ(exit_code("reproduce --quick --threads 2 --out " + dir.string()), 0);
  std::ifstream in(dir / "REPORT.md");
  std::stringstream text;
  text << in.rdbuf();
  for (const char* expected : {"22.3 %", "19.7 %", "u* = 0.500000", "## Differences from the paper"})
    EXPECT_THAT(text.str(), ::testing::HasSubstr(expected));
  for (const char* png : {"bifurcation.png", "blocking-trajectories.png", "map-blocking.png",
                          "sweep-savings.png", "gains-saving.png"})
    EXPECT_GT(fs::file_size(dir / png), 10000u) << png;
  fs::remove_all(dir);
}

}  // namespace
