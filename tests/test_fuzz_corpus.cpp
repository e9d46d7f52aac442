// The stored fuzzing corpus (tests/fuzz/corpus, from scripts/fuzz) replayed through
// the fuzz targets' functions: under the sanitizer suite, any report fails the test.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "fuzz_inputs.h"

namespace {

namespace fs = std::filesystem;

// Feeds every file of corpus/NAME to fn; returns how many there were.
template <class Fn>
int replay(const std::string& name, Fn fn) {
  int count = 0;
  for (const auto& e : fs::directory_iterator(fs::path(SIDESTEP_FUZZ_CORPUS) / name)) {
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    SCOPED_TRACE(e.path().string());
    fn(text.str());
    ++count;
  }
  return count;
}

TEST(FuzzCorpus, ScenarioTextsReplayCleanly) {
  EXPECT_GE(replay("scenario_text", sidestep::fuzz::scenario_text), 100);
}

TEST(FuzzCorpus, SetLinesReplayCleanly) {
  EXPECT_GE(replay("set_lines", sidestep::fuzz::set_lines), 100);
}

TEST(FuzzCorpus, ShardCsvsReplayCleanly) {
  EXPECT_GE(replay("shard_csv", sidestep::fuzz::shard_csv), 100);
}

}  // namespace

// The same corpus through the command line: every input exits 0, 1 or 2 (under the
// sanitizer suite a report exits 86, a crash is a signal).
namespace {

int exit_code(const std::vector<std::string>& args) {
  const std::string bin = std::string(SIDESTEP_BIN) + "/sidestep";
  std::vector<char*> argv{const_cast<char*>(bin.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO), ::dup2(null, STDERR_FILENO);
    ::execv(bin.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::vector<fs::path> corpus(const std::string& name) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(SIDESTEP_FUZZ_CORPUS) / name)) out.push_back(e.path());
  return out;
}

TEST(FuzzCorpus, TheCommandLineExitsZeroOneOrTwoOnEveryInput) {
  const std::string blocking = std::string(SIDESTEP_SCENARIOS) + "/blocking.toml";
  for (const fs::path& p : corpus("scenario_text"))
    EXPECT_LE(exit_code({"run", p.string(), "--max-work", "1e6", "--quiet"}), 2) << p;
  for (const fs::path& p : corpus("shard_csv"))
    EXPECT_LE(exit_code({"merge", p.string(), "--quiet"}), 2) << p;
  for (const fs::path& p : corpus("set_lines")) {
    std::vector<std::string> args{"run", blocking, "--max-work", "1e6", "--quiet"};
    std::ifstream in(p, std::ios::binary);
    for (std::string line; std::getline(in, line) && args.size() < 40;) args.push_back("--set=" + line);
    EXPECT_LE(exit_code(args), 2) << p;
  }
}

}  // namespace
