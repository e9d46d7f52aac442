// sidestep bench and run --threads from the command line.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <regex>
#include <string>
#include <sys/wait.h>

namespace {

struct Output {
  int code;
  std::string out;
};

Output sidestep(const std::string& args) {
  const std::string cmd = std::string(SIDESTEP_BIN) + "/sidestep " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (p && std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = p ? pclose(p) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(BenchCli, PrintsRateNanosecondsAndMemory) {
  const Output o = sidestep("bench --aircraft 300 --steps 5 --threads 2");
  ASSERT_EQ(o.code, 0) << o.out;
  EXPECT_TRUE(std::regex_search(o.out, std::regex("(^|\n)[0-9]+ aircraft-steps/s\n"))) << o.out;
  EXPECT_TRUE(std::regex_search(o.out, std::regex("[0-9.]+ ns per aircraft-step"))) << o.out;
  EXPECT_TRUE(std::regex_search(o.out, std::regex("peak memory [0-9.]+ MB"))) << o.out;
}

TEST(BenchCli, ShuffledCrowdIsSteppedInTheSpatialOrder) {
  // 4096 aircraft or more in a file's random order: stepped in the Z-order of the starts.
  const Output o = sidestep("bench --aircraft 5000 --steps 3 --shuffle");
  ASSERT_EQ(o.code, 0) << o.out;
  EXPECT_NE(o.out.find("stepped in the spatial order of the starts"), std::string::npos) << o.out;
  const Output small = sidestep("bench --aircraft 300 --steps 3 --shuffle");
  ASSERT_EQ(small.code, 0) << small.out;
  EXPECT_EQ(small.out.find("spatial order"), std::string::npos) << small.out;  // one chunk
}

TEST(BenchCli, BadOptionsExitTwoAndNameTheOption) {
  for (const char* args : {"bench --aircraft 1", "bench --threads 0", "bench --steps x",
                           "bench --bogus", "run " SIDESTEP_SCENARIOS "/eight.toml --threads 0"}) {
    const Output o = sidestep(args);
    EXPECT_EQ(o.code, 2) << args;
    EXPECT_NE(o.out.find("--"), std::string::npos) << o.out;
  }
}

TEST(BenchCli, RunGivesTheSameSummaryOnThreeThreads) {
  const std::string file = SIDESTEP_SCENARIOS "/eight.toml --seed 3 --json -";
  const Output one = sidestep("run " + file), three = sidestep("run " + file + " --threads 3");
  ASSERT_EQ(one.code, 0);
  EXPECT_EQ(one.out, three.out);
}

}  // namespace
