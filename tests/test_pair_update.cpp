// update_pairs in chunks: the same pair states and per-aircraft index for any number
// of chunks, and the index lists exactly each aircraft's pairs in increasing order.
#include <gtest/gtest.h>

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

struct Result {
  std::vector<PairState> pairs;
  std::vector<int> offsets, index;
};

// Five rounds of pair lists; each round adds 1 to every pair's z[0], which survives
// only while the pair persists.
Result run_chunks(int n, int chunks, ThreadPool* pool) {
  State st;
  Result r;
  PairUpdateWork w;
  const std::vector<AircraftPair> all = random_pairs(n, 3.0, 1);
  for (std::uint64_t round = 1; round <= 5; ++round) {
    std::vector<AircraftPair> pairs;  // 80% of `all`, another 80% every round
    for (const AircraftPair& p : all)
      if (unit_uniform(splitmix64(stream_key(round, static_cast<std::uint64_t>(p.first * n + p.second)))) < 0.8)
        pairs.push_back(p);
    FoundPairs found;
    split_pairs(pairs, static_cast<std::size_t>(n), chunks, found);
    update_pairs(found, st, r.offsets, r.index, w, pool);
    EXPECT_EQ(st.pairs.size(), pairs.size());
    for (PairState& p : st.pairs) p.z[0] += 1.0;  // survives only where the pair persists
  }
  r.pairs = st.pairs;
  return r;
}

TEST(PairUpdate, ChunksGiveTheSameStatesAndIndex) {
  const int n = 600;
  ThreadPool pool(3);
  const Result one = run_chunks(n, 1, nullptr);
  for (int chunks : {2, 3, 7}) {
    const Result many = run_chunks(n, chunks, chunks <= 3 ? &pool : nullptr);
    ASSERT_EQ(many.pairs.size(), one.pairs.size());
    for (std::size_t k = 0; k < one.pairs.size(); ++k) {
      EXPECT_EQ(many.pairs[k].i, one.pairs[k].i);
      EXPECT_EQ(many.pairs[k].j, one.pairs[k].j);
      EXPECT_EQ(many.pairs[k].z[0], one.pairs[k].z[0]) << chunks << " chunks, pair " << k;
    }
    EXPECT_EQ(many.offsets, one.offsets) << chunks;
    EXPECT_EQ(many.index, one.index) << chunks;
  }
  // The index against a direct listing of each aircraft's pairs.
  std::vector<std::vector<int>> direct(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < one.pairs.size(); ++k) {
    direct[static_cast<std::size_t>(one.pairs[k].i)].push_back(2 * static_cast<int>(k));
    direct[static_cast<std::size_t>(one.pairs[k].j)].push_back(2 * static_cast<int>(k) + 1);
  }
  for (std::size_t a = 0; a < direct.size(); ++a) {
    const std::vector<int> row(one.index.begin() + one.offsets[a], one.index.begin() + one.offsets[a + 1]);
    ASSERT_EQ(row, direct[a]) << "aircraft " << a;
  }
  // Some pairs persisted through all five rounds, some are new in the last.
  int kept = 0, fresh = 0;
  for (const PairState& p : one.pairs) kept += p.z[0] == 5.0, fresh += p.z[0] == 1.0;
  EXPECT_GT(kept, 0);
  EXPECT_GT(fresh, 0);
}

TEST(PairUpdate, ReportsWhetherThePairsChanged) {
  State st;
  PairUpdateWork w;
  std::vector<int> offsets, index;
  const std::vector<AircraftPair> pairs = {{0, 1}, {0, 3}, {2, 3}};
  FoundPairs found;
  split_pairs(pairs, 4, 2, found);
  EXPECT_TRUE(update_pairs(found, st, offsets, index, w, nullptr));
  st.pairs[1].z[1] = 0.5;
  EXPECT_FALSE(update_pairs(found, st, offsets, index, w, nullptr));
  EXPECT_EQ(st.pairs[1].z[1], 0.5);
  EXPECT_EQ(offsets, (std::vector<int>{0, 2, 3, 4, 6}));
  EXPECT_EQ(index, (std::vector<int>{0, 2, 1, 4, 3, 5}));  // 2 k + side
  EXPECT_EQ(index_pair(index[5]), 2u);
  EXPECT_EQ(index_side(index[5]), 1);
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
