// Output paths of every command: '-' is standard output for text, refused for binary
// outputs; empty paths and one file named twice fail before any work; a signal
// leaves no temporary file; hostile numbers on the command line exit 2.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>

#include "cli_run.h"

namespace sidestep::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

class CliOutputs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("sidestep_outputs_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  // Every file the test's folder holds, by name.
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  CliResult sidestep(const std::string& args) const { return run_sidestep(args, dir); }
  fs::path dir;
  const std::string scenarios = SIDESTEP_SCENARIOS;
  const std::string blocking = scenarios + "/blocking.toml", spec = scenarios + "/sweep-paper.toml";
};

TEST_F(CliOutputs, DashIsStandardOutputForEveryTextOutput) {
  const CliResult run = sidestep("run " + blocking + " --csv -");
  EXPECT_EQ(run.code, 0) << run.err;
  EXPECT_THAT(run.out, StartsWith("t,id,x,y,heading"));
  const CliResult json = sidestep("run " + blocking + " --json - --csv trace.csv");
  EXPECT_THAT(json.out, StartsWith("{"));
  EXPECT_EQ(sidestep("sweep " + spec + " --runs 3 --csv s.csv --quiet").code, 0);
  const CliResult sweep = sidestep("sweep " + spec + " --runs 3 --csv -");
  EXPECT_EQ(sweep.out, slurp_file(dir / "s.csv"));
  const CliResult merge = sidestep("merge s.csv --csv -");
  EXPECT_EQ(merge.out, slurp_file(dir / "s.csv"));
  const CliResult map = sidestep("map " + blocking + " --x opinion.k1=1:2:2 --y opinion.k2=0.1:0.2:2 --csv -");
  EXPECT_EQ(map.code, 0) << map.err;
  EXPECT_THAT(map.out, StartsWith("ix,iy,opinion.k1,opinion.k2"));
  EXPECT_EQ(files(), (std::vector<std::string>{"s.csv", "trace.csv"}));  // no file named '-'
}

TEST_F(CliOutputs, BinaryOutputsRefuseDash) {
  for (const std::string& args :
       {"render " + blocking + " --out -", std::string("bifurcation --out -"),
        "map " + blocking + " --x opinion.k1=1:2:2 --y opinion.k2=0.1:0.2:2 --png saving=-"}) {
    const CliResult r = sidestep(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_THAT(r.err, HasSubstr("'-' (standard output) is only for text outputs")) << args;
  }
  EXPECT_TRUE(files().empty());
}

TEST_F(CliOutputs, EmptyPathsAndOneFileTwiceFailBeforeAnyWork) {
  for (const std::string& args :
       {"run " + blocking + " --json ''", "run " + blocking + " --csv ''",
        "sweep " + spec + " --runs 2 --csv ''", "render " + blocking + " --out ''"}) {
    const CliResult r = sidestep(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_THAT(r.err, HasSubstr(": empty path")) << args;
  }
  for (const std::string& args :
       {"run " + blocking + " --json x --csv ./x", "sweep " + spec + " --json x --csv x",
        "run " + blocking + " --json - --csv -",
        "map " + blocking + " --x opinion.k1=1:2:2 --y opinion.k2=0.1:0.2:2 --png saving=x.png --png blocking=x.png"}) {
    const CliResult r = sidestep(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_FALSE(r.err.empty()) << args;
  }
  EXPECT_THAT(sidestep("run " + blocking + " --json x --csv ./x").err, HasSubstr("--json x: the same file as --csv ./x"));
  EXPECT_TRUE(files().empty());
}

TEST_F(CliOutputs, MapChecksEveryOutputBeforeFlyingACell) {
  const std::string map = "map " + blocking + " --x opinion.k1=1:2:2 --y opinion.k2=0.1:0.2:2 ";
  const CliResult r = sidestep(map + "--png saving=ok.png --png blocking=/nonexistent/b.png");
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr("/nonexistent/b.png: cannot write the output file"));
  EXPECT_THAT(sidestep(map + "--png saving=x.jpg").err, HasSubstr("the file name must end in .png"));
  EXPECT_TRUE(files().empty());
}

TEST_F(CliOutputs, HostileNumbersOnTheCommandLineExitTwo) {
  for (const std::string& args :
       {"sweep " + spec + " --runs 9223372036854775807 --shard 2/2", "sweep " + spec + " --runs 1000000000",
        "sweep " + spec + " --threads 100000", "sweep " + spec + " --set sweep.bogus=3",
        "run " + scenarios + "/ring-1000.toml --csv ring.csv", "run " + blocking + " --set sim.dt=1e-12",
        "run " + blocking + " --max-work 100", "render " + blocking + " --out v.mp4 --fps 240 --speed 0.001",
        "map " + blocking + " --x opinion.k1=1:2:1000 --y opinion.k2=0.1:0.2:1000 --csv m.csv"}) {
    const CliResult r = sidestep(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << args;
  }
  EXPECT_THAT(sidestep("run " + scenarios + "/ring-1000.toml --csv ring.csv").err,
              HasSubstr("--csv: 9e+07 trace rows (1000 aircraft x 90000 steps"));
  EXPECT_TRUE(files().empty());
}

TEST_F(CliOutputs, AnEmptyShardSummarisesItsOwnSeed) {
  // 2 runs in 3 shards: [0, 0), [0, 1), [1, 2).
  const CliResult r = sidestep("sweep " + spec + " --runs 2 --shard 1/3 --seed 7 --json j.json");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("sweep of 0 runs (seed 7)"));  // it said seed 0
  EXPECT_THAT(slurp_file(dir / "j.json"), HasSubstr("\"seed\": 7"));
}

// SIGTERM and SIGINT in the middle of a long trace: the temporary goes, the signal kills.
TEST_F(CliOutputs, ASignalLeavesNoTemporaryFile) {
  for (int sig : {SIGTERM, SIGINT}) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const std::string bin = std::string(SIDESTEP_BIN) + "/sidestep";
      const std::string out = (dir / "ring.csv").string(), ring = scenarios + "/ring-1000.toml";
      ::execl(bin.c_str(), bin.c_str(), "run", ring.c_str(), "--csv", out.c_str(), "--max-work",
              "1e12", "--quiet", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    const auto started = std::chrono::steady_clock::now();
    while (files().empty() && std::chrono::steady_clock::now() - started < std::chrono::seconds(60))
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ASSERT_EQ(files().size(), 1u);
    EXPECT_THAT(files()[0], StartsWith("ring.csv.tmp."));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    ::kill(pid, sig);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "signal " << sig;
    EXPECT_TRUE(files().empty()) << "signal " << sig << " left " << files()[0];
  }
}

}  // namespace
}  // namespace sidestep::testing
