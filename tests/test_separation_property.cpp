// Property: over hundreds of random two-aircraft encounters with heading noise, with
// and without opinions, no pair comes closer than radius - separation_tolerance
// (heading noise is added after the filter, so it alone can dip a little below r).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/run.h"
#include "core/scenario_check.h"

namespace sidestep {
namespace {

Scenario random_encounter(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Scenario s = default_scenario();
  s.name = "random";
  s.sim.duration = 120.0;
  s.sim.seed = rng();
  s.model.noise_std = 0.02 * (u(rng) + 1.0) / 2.0;  // 0 .. 0.02 rad per step
  s.opinion.enabled = u(rng) > 0.0;
  s.opinion.communication = u(rng) > 0.5;
  // Two aircraft heading for a common region from random directions.
  for (int k = 0; k < 2; ++k) {
    AircraftDef& a = s.aircraft.emplace_back();
    a.name = std::to_string(k + 1);
    const double dir = M_PI * u(rng), len = 10.0 + 5.0 * u(rng);
    const Vec2 via{2.0 * u(rng), 2.0 * u(rng)};
    a.start = {via[0] - len * std::cos(dir), via[1] - len * std::sin(dir)};
    a.target = {via[0] + len * std::cos(dir), via[1] + len * std::sin(dir)};
  }
  return s;
}

TEST(SeparationProperty, RandomEncountersKeepTheRadius) {
  std::mt19937_64 rng(12);
  int close_encounters = 0;
  for (int n = 0; n < 300; ++n) {
    const Scenario s = random_encounter(rng);
    if (find_problem(s)) continue;  // e.g. starts closer than the radius
    const Summary r = run(s).summary;
    EXPECT_EQ(r.safety_violations, 0) << "encounter " << n;
    EXPECT_GE(r.min_separation, s.model.radius - s.model.separation_tolerance)
        << "encounter " << n;
    close_encounters += r.min_separation < 2.0 * s.model.radius;
  }
  EXPECT_GT(close_encounters, 50);  // the filter really was exercised
}

}  // namespace
}  // namespace sidestep
