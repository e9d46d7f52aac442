// This step's pairs and their per-aircraft index in chunks: the same list and index for
// any number of chunks, the index lists exactly each aircraft's pairs in increasing
// order, and each pair finds where it stood before the step.
#include <gtest/gtest.h>

#include <map>

#include "core/encounters.h"
#include "core/headroom.h"
#include "core/pair_update.h"
#include "core/rng.h"
#include "core/thread_pool.h"

namespace sidestep {
namespace {

// Random sorted pairs (i < j) over n aircraft, about `per_aircraft` per aircraft.
std::vector<AircraftPair> random_pairs(int n, double per_aircraft, std::uint64_t seed) {
  std::vector<AircraftPair> pairs;
  const std::uint64_t key = stream_key(seed, 5);
  std::uint64_t draw = 0;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (unit_uniform(splitmix64(key ^ draw++)) < per_aircraft / n) pairs.emplace_back(i, j);
  return pairs;
}

// 80 % of `all`, another 80 % in each round.
std::vector<AircraftPair> round_of(const std::vector<AircraftPair>& all, int n, std::uint64_t round) {
  std::vector<AircraftPair> pairs;
  for (const AircraftPair& p : all)
    if (unit_uniform(splitmix64(stream_key(round, static_cast<std::uint64_t>(p.first * n + p.second)))) < 0.8)
      pairs.push_back(p);
  return pairs;
}

struct Result {
  std::vector<AircraftPair> pairs;
  std::vector<int> offsets, index;
};

// Five rounds of pair lists, indexed in `chunks` chunks.
Result run_chunks(int n, int chunks, ThreadPool* pool) {
  Result r;
  PairUpdateWork w;
  const std::vector<AircraftPair> all = random_pairs(n, 3.0, 1);
  for (std::uint64_t round = 1; round <= 5; ++round) {
    const std::vector<AircraftPair> pairs = round_of(all, n, round);
    FoundPairs found;
    split_pairs(pairs, static_cast<std::size_t>(n), chunks, found);
    index_pairs(found, r.offsets, r.index, w, pool);
    EXPECT_EQ(w.pairs, pairs) << "round " << round;
  }
  r.pairs = w.pairs;
  return r;
}

TEST(PairUpdate, ChunksGiveTheSameListAndIndex) {
  const int n = 600;
  ThreadPool pool(3);
  const Result one = run_chunks(n, 1, nullptr);
  for (int chunks : {2, 3, 7}) {
    const Result many = run_chunks(n, chunks, chunks <= 3 ? &pool : nullptr);
    EXPECT_EQ(many.pairs, one.pairs) << chunks;
    EXPECT_EQ(many.offsets, one.offsets) << chunks;
    EXPECT_EQ(many.index, one.index) << chunks;
  }
  // The index against a direct listing of each aircraft's pairs.
  std::vector<std::vector<int>> direct(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < one.pairs.size(); ++k) {
    direct[static_cast<std::size_t>(one.pairs[k].first)].push_back(2 * static_cast<int>(k));
    direct[static_cast<std::size_t>(one.pairs[k].second)].push_back(2 * static_cast<int>(k) + 1);
  }
  for (std::size_t a = 0; a < direct.size(); ++a) {
    const std::vector<int> row(one.index.begin() + one.offsets[a], one.index.begin() + one.offsets[a + 1]);
    ASSERT_EQ(row, direct[a]) << "aircraft " << a;
  }
}

TEST(PairUpdate, ReportsWhetherTheIndexWasRebuilt) {
  PairUpdateWork w;
  std::vector<int> offsets, index;
  const std::vector<AircraftPair> pairs = {{0, 1}, {0, 3}, {2, 3}};
  FoundPairs found;
  split_pairs(pairs, 4, 2, found);
  EXPECT_TRUE(index_pairs(found, offsets, index, w, nullptr));
  EXPECT_FALSE(index_pairs(found, offsets, index, w, nullptr));
  EXPECT_EQ(offsets, (std::vector<int>{0, 2, 3, 4, 6}));
  EXPECT_EQ(index, (std::vector<int>{0, 2, 1, 4, 3, 5}));  // 2 k + side
  EXPECT_EQ(index_pair(index[5]), 2u);
  EXPECT_EQ(index_side(index[5]), 1);
  const std::vector<AircraftPair> other = {{0, 1}, {1, 3}, {2, 3}};  // same count, one differs
  split_pairs(other, 4, 2, found);
  EXPECT_TRUE(index_pairs(found, offsets, index, w, nullptr));
  EXPECT_EQ(w.pairs, other);
  EXPECT_EQ(index, (std::vector<int>{0, 1, 2, 4, 3, 5}));
}

// pairs_before against a map from (i, j) to the position before, on every block of
// every round: blocks that start anywhere, empty ones, and lists with nothing before.
TEST(PairUpdate, EachPairFindsWhereItStoodBefore) {
  const int n = 300;
  const std::vector<AircraftPair> all = random_pairs(n, 3.0, 2);
  std::vector<PairState> before;  // round 0: none
  int carried = 0, fresh = 0;
  for (std::uint64_t round = 1; round <= 4; ++round) {
    const std::vector<AircraftPair> now = round_of(all, n, round);
    std::map<AircraftPair, int> where;
    for (std::size_t k = 0; k < before.size(); ++k)
      where[{before[k].i, before[k].j}] = static_cast<int>(k);
    for (std::size_t block : {std::size_t{1}, std::size_t{7}, std::size_t{256}, now.size() + 1}) {
      std::vector<int> out(now.size(), -2);
      for (std::size_t b = 0; b < now.size(); b += block) {
        const std::size_t e = std::min(now.size(), b + block);
        pairs_before(std::span<const AircraftPair>(now.data() + b, e - b), before, out.data() + b);
      }
      for (std::size_t k = 0; k < now.size(); ++k) {
        const auto it = where.find(now[k]);
        ASSERT_EQ(out[k], it == where.end() ? -1 : it->second) << "round " << round << ", pair " << k;
        (it == where.end() ? fresh : carried) += block == 1;
      }
    }
    pairs_before(std::span<const AircraftPair>(), before, nullptr);  // nothing to find: no write
    before.assign(now.size(), PairState{});
    for (std::size_t k = 0; k < now.size(); ++k) before[k].i = now[k].first, before[k].j = now[k].second;
  }
  EXPECT_GT(carried, 0);
  EXPECT_GT(fresh, 0);
}

// The step's per-pair arrays grow with a quarter of headroom, so a pair count that
// creeps up does not move (copy) them again at once.
TEST(PairUpdate, ArraysGrowWithAQuarterOfHeadroom) {
  std::vector<double> v;
  resize_with_headroom(v, 1000);
  EXPECT_EQ(v.size(), 1000u);
  EXPECT_GE(v.capacity(), 1250u);
  const double* const before = v.data();
  resize_with_headroom(v, 1200);  // within the headroom: the same storage
  EXPECT_EQ(v.data(), before);
  resize_with_headroom(v, 900);
  EXPECT_EQ(v.data(), before);
  resize_with_headroom(v, 2000);
  EXPECT_EQ(v.size(), 2000u);
  EXPECT_GE(v.capacity(), 2500u);
}

}  // namespace
}  // namespace sidestep
