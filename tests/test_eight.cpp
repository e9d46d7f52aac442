// scenarios/eight.toml: everyone arrives, nobody blocks, nobody loses separation, and
// each aircraft meets three others, one at a time.
#include <gtest/gtest.h>

#include <set>

#include "core/run.h"
#include "core/scenario_io.h"

namespace sidestep {
namespace {

TEST(Eight, EveryoneArrivesWithoutBlockingOrLossOfSeparation) {
  for (int seed : {1, 2, 3, 4}) {
    const ScenarioLoad l = load_scenario_file(SIDESTEP_SCENARIOS "/eight.toml",
                                              {"sim.seed=" + std::to_string(seed)});
    ASSERT_TRUE(l.ok()) << l.error;
    const std::size_t n = l.scenario.aircraft.size();
    ASSERT_EQ(n, 8u);
    // Who meets whom: a pair is in conflict while either desired heading is inside
    // that aircraft's unsafe arc of the pair.
    std::vector<std::set<int>> met(n);
    int most_at_once = 0;
    const RunResult r = run(l.scenario, [&](const State&, const StepOutput& w) {
      std::vector<int> now(n, 0);
      for (std::size_t k = 0; k < w.pair.aircraft.size(); ++k) {
        const auto [i, j] = w.pair.aircraft[k];
        if (!inside(w.pair.command[k].arc[0], w.commands.desired[static_cast<std::size_t>(i)]) &&
            !inside(w.pair.command[k].arc[1], w.commands.desired[static_cast<std::size_t>(j)]))
          continue;
        met[static_cast<std::size_t>(i)].insert(j), ++now[static_cast<std::size_t>(i)];
        met[static_cast<std::size_t>(j)].insert(i), ++now[static_cast<std::size_t>(j)];
      }
      for (int c : now) most_at_once = std::max(most_at_once, c);
    });
    EXPECT_EQ(r.summary.safety_violations, 0) << "seed " << seed;
    EXPECT_EQ(r.summary.infeasible_steps, 0) << "seed " << seed;
    for (const AircraftSummary& a : r.summary.aircraft) {
      EXPECT_TRUE(a.arrived) << a.name << " seed " << seed;
      EXPECT_LT(a.time_blocking, 1.0) << a.name << " seed " << seed;
      EXPECT_EQ(met[static_cast<std::size_t>(a.id)].size(), 3u) << a.name << " seed " << seed;
    }
    EXPECT_EQ(most_at_once, 1) << "seed " << seed;  // one pair at a time
  }
}

}  // namespace
}  // namespace sidestep
