// The estimates of the other's opinion (docs/model.md, "The estimate"): the paper's
// heading estimate (E11) reads the other's mirror-image filter correction and flips
// both opinions as the filter activates; the rotation estimate reads the turn of the
// line of sight, which both aircraft see alike, and does not; the blend (the default)
// weighs the two by how alike the headings are.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "core/opinion.h"
#include "core/run.h"
#include "core/safety_filter.h"
#include "scenario_fixture.h"

namespace sidestep {
namespace {

// Two aircraft both passing on their left (z > 0, E10 turns counter-clockwise): the
// line of sight turns clockwise, and the rotation estimate says z > 0 to both.
TEST(RotationEstimate, BothPassingLeftReadsPositive) {
  // A at the origin heading east, B at (10, 0) heading west, both veering left.
  const double veer = 0.3;  // rad
  const double vax = std::cos(veer), vay = std::sin(veer);
  const double vbx = std::cos(kPi + veer), vby = std::sin(kPi + veer);
  const double rx = 10.0, ry = 0.0, rvx = vbx - vax, rvy = vby - vay;
  const double beta_dot = (rx * rvy - ry * rvx) / (rx * rx + ry * ry);  // E7
  EXPECT_LT(beta_dot, 0.0);
  EXPECT_GT(rotation_estimate(beta_dot, 0.05), 1.0);  // towards pi/2 as |beta_dot| >> eps
  EXPECT_DOUBLE_EQ(rotation_estimate(-beta_dot, 0.05), -rotation_estimate(beta_dot, 0.05));
  EXPECT_EQ(rotation_estimate(0.0, 0.05), 0.0);
}

// The flip-flop: with the heading estimate the symmetric encounter blocks in spells
// of whole periods of 0.08 s (the opinions flip every few steps once the filter
// activates, up to 0.64 s over these seeds); with the rotation estimate they settle on
// one side at once and a spell lasts a few steps.
TEST(RotationEstimate, NoFlipFlopWhenTheFilterActivates) {
  const int seeds = 20;
  auto spells = [&](const char* estimate) {  // {longest, mean} over the seeds, s
    double longest = 0.0, sum = 0.0;
    for (int seed = 1; seed <= seeds; ++seed) {
      const double b = run(testing::shipped("symmetric.toml", {"sim.seed=" + std::to_string(seed),
                                                                estimate}))
                           .summary.longest_blocking;
      longest = std::max(longest, b), sum += b;
    }
    return std::pair(longest, sum / seeds);
  };
  const auto heading = spells("opinion.estimate=heading");
  const auto rotation = spells("opinion.estimate=rotation");
  const auto blend = spells("opinion.estimate=blend");
  EXPECT_GE(heading.first, 0.3);
  EXPECT_GE(heading.second, 0.15);
  EXPECT_LT(rotation.first, 0.1);
  EXPECT_LT(blend.first, 0.25);  // head-on, the blend is mostly the rotation estimate
  EXPECT_LT(blend.second, heading.second / 2);
  std::printf("longest blocking, symmetric seeds 1-%d (max, mean s): heading %.2f %.3f, "
              "rotation %.2f %.3f, blend %.2f %.3f\n", seeds, heading.first, heading.second,
              rotation.first, rotation.second, blend.first, blend.second);
}

// Blocking spells: with the default (blend) estimate, 20 seeds of the symmetric
// encounter and 5 of the eight-aircraft swap never block longer than a quarter of a
// second, and keep separation.
TEST(RotationEstimate, ShortBlockingAndSeparationKept) {
  for (const char* file : {"symmetric.toml", "eight.toml"}) {
    const int seeds = std::string(file) == "eight.toml" ? 5 : 20;
    for (int seed = 1; seed <= seeds; ++seed) {
      const Summary r = run(testing::shipped(file, {"sim.seed=" + std::to_string(seed)})).summary;
      EXPECT_LT(r.longest_blocking, 0.25) << file << " seed " << seed;
      EXPECT_EQ(r.safety_violations, 0) << file << " seed " << seed;
      for (const AircraftSummary& a : r.aircraft) EXPECT_TRUE(a.arrived) << file << " seed " << seed;
    }
  }
}

}  // namespace
}  // namespace sidestep
