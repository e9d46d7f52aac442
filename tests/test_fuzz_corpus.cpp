// The stored fuzzing corpus (tests/fuzz/corpus, from scripts/fuzz) replayed through
// the fuzz targets' functions: under the sanitizer suite, any report fails the test.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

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
  EXPECT_GE(replay("scenario_text", sidestep::fuzz::scenario_text), 3);
}

TEST(FuzzCorpus, SetLinesReplayCleanly) {
  EXPECT_GE(replay("set_lines", sidestep::fuzz::set_lines), 3);
}

TEST(FuzzCorpus, ShardCsvsReplayCleanly) {
  EXPECT_GE(replay("shard_csv", sidestep::fuzz::shard_csv), 3);
}

}  // namespace
