// core/runs_at_once.h (the runs of sweep, map and `crowds --jobs`): every job once, never
// more than asked for at a time, and a job's exception back on the caller with no job
// started after it.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/runs_at_once.h"

namespace sidestep {
namespace {

TEST(RunsAtOnce, EveryJobOnceAndAtMostTheAskedNumberAtATime) {
  for (int at_once : {1, 2, 3, 8}) {
    std::vector<std::atomic<int>> ran(40);
    std::atomic<int> running{0}, most{0};
    run_at_once(ran.size(), at_once, [&](std::size_t k) {
      const int now = running.fetch_add(1) + 1;
      for (int seen = most.load(); now > seen && !most.compare_exchange_weak(seen, now);) {
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      ran[k].fetch_add(1);
      running.fetch_sub(1);
    });
    for (std::size_t k = 0; k < ran.size(); ++k) EXPECT_EQ(ran[k].load(), 1) << k;
    EXPECT_LE(most.load(), at_once);
    EXPECT_GE(most.load(), 1);
  }
}

TEST(RunsAtOnce, AJobsExceptionReachesTheCallerAndStopsTheRest) {
  std::vector<int> ran;  // one at a time: no lock needed
  try {
    run_at_once(5, 1, [&](std::size_t k) {
      ran.push_back(static_cast<int>(k));
      if (k == 2) throw std::runtime_error("job 2 failed");
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "job 2 failed");
  }
  EXPECT_EQ(ran, (std::vector<int>{0, 1, 2}));  // in order, none after the failure
  run_at_once(0, 4, [](std::size_t) { FAIL() << "no jobs, no calls"; });
}

}  // namespace
}  // namespace sidestep
