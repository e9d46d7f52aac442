// Shard CSVs name their sweep; merge joins only the shards of one sweep, names missing
// shards by number and refuses every truncation of a file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "core/sweep.h"
#include "core/sweep_csv.h"
#include "core/sweep_merge.h"
#include "core/sweep_spec.h"

namespace sidestep {
namespace {

using ::testing::HasSubstr;

SweepSpec paper_spec() {
  const SweepSpecLoad load = load_sweep_spec(std::string(SIDESTEP_SCENARIOS) + "/sweep-paper.toml");
  EXPECT_TRUE(load.ok()) << load.error;
  return load.spec;
}

ShardHeader header(int k, int n, std::int64_t runs = 5) {
  ShardHeader h;
  h.spec = "sweep-paper.toml", h.spec_hash = text_hash("spec text"), h.seed = 1;
  h.sets = {"model.noise_std=0.02", "name=two\nlines"};
  h.runs = runs, h.shard = k, h.shards = n;
  return h;
}

std::string shard_text(const ShardHeader& h) {
  const RunBlock b = shard_block(h.runs, h.shard, h.shards);
  SweepSpec spec = paper_spec();
  spec.seed = h.seed;
  std::ostringstream out;
  write_sweep_csv(out, h, run_sweep(spec, b.first, b.last, 1), 2);
  return out.str();
}

SweepCsvLoad read(const std::string& text, const std::string& name = "s.csv") {
  std::istringstream in(text);
  return read_sweep_csv(in, name);
}

ShardFile file(const std::string& path, const ShardHeader& h) {
  SweepCsvLoad l = read(shard_text(h), path);
  EXPECT_TRUE(l.ok()) << l.error;
  return {path, l};
}

TEST(Shards, TheHeaderReadsBack) {
  const SweepCsvLoad l = read(shard_text(header(2, 3)));
  ASSERT_TRUE(l.ok()) << l.error;
  EXPECT_EQ(l.header.spec, "sweep-paper.toml");
  EXPECT_EQ(l.header.sets, header(2, 3).sets);  // the newline survives its escape
  EXPECT_EQ(l.header.shard, 2);
  EXPECT_EQ(l.header.shards, 3);
  EXPECT_EQ(l.records.size(), 2u);  // runs 1 and 2 of 5
  EXPECT_EQ(l.records.front().run, 1);
}

// The fuzzer's finding (tests/fuzz/corpus/shard_csv/spec-hash-escape): a spec_hash
// with a backslash read as something the writer wrote back differently, so a shard did
// not read back as itself. The hash is text_hash's 16 hex digits or an error.
TEST(Shards, TheSpecHashIsSixteenHexDigits) {
  const std::string good = shard_text(header(2, 3));
  const std::string line = "# spec_hash: " + text_hash("spec text") + "\n";
  ASSERT_NE(good.find(line), std::string::npos);
  for (const std::string bad : {"c45e7b81060\\ 7a9f3", "C45E7B8106007A9F", "c45e7b81060", ""}) {
    std::string text = good;
    text.replace(text.find(line), line.size(), "# spec_hash: " + bad + "\n");
    const SweepCsvLoad l = read(text);
    EXPECT_FALSE(l.ok()) << bad;
    EXPECT_THAT(l.error, HasSubstr("s.csv:3: spec_hash: expected 16 hexadecimal digits")) << bad;
  }
}

TEST(Shards, EveryTruncationOfAShardIsAnError) {
  const std::string text = shard_text(header(2, 3));
  for (std::size_t n = 0; n < text.size(); ++n)
    EXPECT_FALSE(read(text.substr(0, n)).ok()) << "a prefix of " << n << " bytes was accepted";
  EXPECT_TRUE(read(text).ok());
}

TEST(Shards, RowsMustBeTheRunsOfTheirShard) {
  const std::string text = shard_text(header(2, 3));
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return read(t).error;
  };
  const std::string row = "\n1,1,";
  EXPECT_THAT(edited(row, "\n-1,1,"), HasSubstr("s.csv:10: run: expected a non-negative integer, got '-1'"));
  EXPECT_THAT(edited(row, "\n0,1,"), HasSubstr("s.csv:10: run: expected run 1 (shard 2/3 holds runs 1 to 2)"));
  EXPECT_THAT(edited(row, "\n1,2,"), HasSubstr("sweep_seed: expected the header's seed 1"));
  EXPECT_THAT(edited("# shard: 2/3", "# shard: 3/2"), HasSubstr("s.csv:8: shard: expected K/N with 1 <= K <= N"));
  EXPECT_THAT(edited("# runs: 5", "# runs: 6"), HasSubstr("s.csv:10: run: expected run 2"));
  EXPECT_THAT(read("run,seed\n").error, HasSubstr("s.csv:1: expected the line '# sidestep sweep'"));
}

TEST(Shards, MergeJoinsTheShardsOfOneSweepInAnyOrder) {
  const MergedSweep m = merge_shards({file("c", header(3, 3)), file("a", header(1, 3)), file("b", header(2, 3))});
  ASSERT_TRUE(m.ok()) << m.error;
  ASSERT_EQ(m.records.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(m.records[i].run, static_cast<std::int64_t>(i));
  EXPECT_EQ(m.header.shard, 1);
  EXPECT_EQ(m.header.shards, 1);
}

TEST(Shards, MergeRefusesMixedSweepsAndNamesMissingShards) {
  auto other = [](auto change) {
    ShardHeader h = header(2, 3);
    change(h);
    return file("other.csv", h);
  };
  const ShardFile a = file("a.csv", header(1, 3)), c = file("c.csv", header(3, 3));
  const auto error = [&](const ShardFile& b) { return merge_shards({a, b, c}).error; };
  EXPECT_THAT(error(other([](ShardHeader& h) { h.spec_hash = text_hash("another spec"); })),
              HasSubstr("other.csv: comes from another sweep than a.csv: the spec"));
  EXPECT_THAT(error(other([](ShardHeader& h) { h.sets.pop_back(); })), HasSubstr("the --set overrides"));
  EXPECT_THAT(error(other([](ShardHeader& h) { h.seed = 2; })), HasSubstr("the seed (2, not 1)"));
  EXPECT_THAT(error(other([](ShardHeader& h) { h.runs = 8; })), HasSubstr("the number of runs (8, not 5)"));
  EXPECT_THAT(merge_shards({a, c}).error, HasSubstr("shard 2 of 3 is missing"));
  EXPECT_THAT(merge_shards({file("half.csv", header(1, 2))}).error, HasSubstr("shard 2 of 2 is missing"));
  EXPECT_THAT(merge_shards({a}).error, HasSubstr("shards 2, 3 of 3 are missing"));
  EXPECT_THAT(merge_shards({a, c, a}).error, HasSubstr("a.csv: shard 1/3 is given twice (also a.csv)"));
}

}  // namespace
}  // namespace sidestep
