// The sweep, merge, map, bifurcation and reproduce commands end to end: outputs and exit codes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "report_reading.h"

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

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs sidestep with args; its exit code, and what it printed (both streams) in `out`.
int run_capture(const std::string& args, std::string& out) {
  const fs::path log = temp("output.txt");
  const int status = std::system((kBin + " " + args + " >" + log.string() + " 2>&1").c_str());
  out = read_text(log);
  fs::remove(log);
  return WEXITSTATUS(status);
}

TEST(ReproCommands, QuickReproductionWritesTheReportAndFigures) {
  const fs::path dir = temp("repro");
  std::string out;
  ASSERT_EQ(run_capture("reproduce --quick --threads 2 --out " + dir.string(), out), 0);
  const std::string text = read_text(dir / "REPORT.md");
  for (const char* expected : {"22.3 %", "19.7 %", "u* = 0.500000", "## Differences from the paper"})
    EXPECT_THAT(text, ::testing::HasSubstr(expected));
  sidestep::report_reading::expect_prose_cites_its_tables(text);
  // The report states the wall time the command measured and printed.
  std::smatch said, wrote;
  ASSERT_TRUE(std::regex_search(text, said, std::regex("in ([0-9.]+) s of wall time")));
  ASSERT_TRUE(std::regex_search(out, wrote, std::regex("REPORT.md.* in ([0-9]+\\.[0-9]) s"))) << out;
  EXPECT_NEAR(std::stod(said[1]), std::stod(wrote[1]), 0.051);
  for (const char* png : {"bifurcation.png", "blocking-trajectories.png", "map-blocking.png", "sweep-savings.png",
                          "gains-saving.png", "symmetric-opinions.png", "eight-trajectories.png"})
    EXPECT_GT(fs::file_size(dir / png), 10000u) << png;
  fs::remove_all(dir);
}

// The shipped scenarios with the blocking encounter on noise seed 7 and the bias of
// the biased encounter turned to the other sign.
fs::path perturbed_scenarios() {
  const fs::path dir = temp("perturbed-scenarios");
  fs::create_directories(dir);
  for (const auto& f : fs::directory_iterator(kScenarios)) {
    std::string text = read_text(f.path());
    if (f.path().filename() == "blocking.toml") text = std::regex_replace(text, std::regex(R"(\nseed = 1\n)"), "\nseed = 7\n");
    if (f.path().filename() == "biased.toml") text = std::regex_replace(text, std::regex("bias = -10.0"), "bias = 10.0");
    std::ofstream(dir / f.path().filename()) << text;
  }
  return dir;
}

TEST(ReproCommands, PerturbedInputsMoveTheProseWithTheTables) {
  const fs::path scenarios = perturbed_scenarios(), dir = temp("repro-perturbed");
  ASSERT_EQ(exit_code("reproduce --quick --threads 2 --scenarios " + scenarios.string() + " --out " + dir.string()), 0);
  const std::string text = read_text(dir / "REPORT.md");
  EXPECT_THAT(text, ::testing::HasSubstr("`scenarios/blocking.toml` (seed 7)"));
  sidestep::report_reading::expect_prose_cites_its_tables(text);
  // b1 = +10 leaves A1 on its unbiased side: the claim follows the sign (the
  // shipped b1 = -10 moves it to the other side, checked above on the real files).
  const std::vector<std::string> side =
      sidestep::report_reading::table_row(text, "A1's strongest opinion (its sign: the side)");
  ASSERT_EQ(side.size(), 3u);
  EXPECT_EQ(side[1][0], '+') << side[1];
  EXPECT_EQ(side[2][0], '+') << side[2];
  EXPECT_THAT(text, ::testing::HasSubstr("it passes on the same side, unlike the paper"));
  fs::remove_all(dir);
  fs::remove_all(scenarios);
}

TEST(ReproCommands, ReproduceNamesABrokenScenarioAndExitsTwo) {
  const fs::path scenarios = perturbed_scenarios(), dir = temp("repro-broken");
  std::ofstream(scenarios / "eight.toml") << "[model]\nradius = -1\n";
  const int status = std::system((kBin + " reproduce --quick --threads 2 --scenarios " + scenarios.string() +
                                  " --out " + dir.string() + " 2>" + (dir.string() + ".err")).c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_THAT(read_text(dir.string() + ".err"), ::testing::HasSubstr("eight.toml"));
  EXPECT_FALSE(fs::exists(dir / "REPORT.md"));
  fs::remove_all(dir);
  fs::remove(dir.string() + ".err");
  fs::remove_all(scenarios);
}

}  // namespace
