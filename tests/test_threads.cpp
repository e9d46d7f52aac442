// The parallel step: the same bits for every thread count.
#include <gtest/gtest.h>

#include <atomic>

#include "core/generators.h"
#include "core/hash.h"
#include "core/simulation.h"
#include "core/thread_pool.h"

namespace sidestep {
namespace {

std::uint64_t hash_after(const Scenario& s, int steps, int threads) {
  State st = initial_state(s);
  StepWork work(threads);
  for (int k = 0; k < steps; ++k) step(s, st, work);
  return state_hash(st);
}

TEST(Threads, StateHashIsTheSameForOneTwoAndThreeThreads) {
  // Big enough that every loop of the step splits into chunks (grain 2048 aircraft).
  Scenario s = benchmark_crowd(7000, 3);
  s.model.goal_tolerance = 2.0;  // some aircraft arrive during the run
  const std::uint64_t one = hash_after(s, 40, 1);
  EXPECT_EQ(hash_after(s, 40, 2), one);
  EXPECT_EQ(hash_after(s, 40, 3), one);
  Scenario other = s;
  other.sim.seed = 4;
  EXPECT_NE(hash_after(other, 40, 1), one);  // the hash does see the noise
}

TEST(Threads, EveryChunkRunsOnceAndCoversTheRange) {
  ThreadPool pool(3);
  for (std::size_t n : {0u, 1u, 5u, 3000u, 10001u}) {
    std::vector<std::atomic<int>> hits(n);
    std::atomic<int> calls{0};
    pool.for_chunks(n, [&](int, std::size_t b, std::size_t e) {
      ++calls;
      for (std::size_t i = b; i < e; ++i) ++hits[i];
    }, 1000);
    EXPECT_EQ(calls.load(), pool.chunks(n, 1000));
    for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << i;
  }
}

}  // namespace
}  // namespace sidestep
