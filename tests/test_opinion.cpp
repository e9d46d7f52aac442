// The opinion dynamics (E8) of two agents with shared attention u and b = 0: neutral
// opinion stable below u* = d / (a + |gamma|), unstable above it; agreement (same
// sign) for gamma > 0 and disagreement for gamma < 0.
#include <gtest/gtest.h>

#include <cmath>

#include "core/opinion.h"

namespace sidestep {
namespace {

struct Pair {
  double z1, z2;
};

// Integrate E8 for both agents (explicit Euler, small step) from a small start.
Pair evolve(const OpinionParams& p, double u, Pair z, double seconds) {
  const double dt = 1e-3;
  for (int k = 0; k < static_cast<int>(seconds / dt); ++k) {
    const double r1 = opinion_rate(p, z.z1, z.z2, u, 0.0);
    const double r2 = opinion_rate(p, z.z2, z.z1, u, 0.0);
    z = {z.z1 + dt * r1, z.z2 + dt * r2};
  }
  return z;
}

OpinionParams params(double d, double a, double gamma) {
  OpinionParams p;
  p.damping = d, p.self_weight = a, p.other_weight = gamma;
  return p;
}

// Does a small perturbation grow, along the agreement [1, 1] or the disagreement
// [1, -1] direction? Judged after a time long against 1/|rate|.
bool neutral_unstable(const OpinionParams& p, double u) {
  for (const Pair z0 : {Pair{1e-6, 1e-6}, Pair{1e-6, -1e-6}}) {
    const Pair z = evolve(p, u, z0, 60.0);
    if (std::abs(z.z1) + std::abs(z.z2) > std::abs(z0.z1) + std::abs(z0.z2)) return true;
  }
  return false;
}

// u* found by bisection on the simulated behaviour, not from the formula.
double numerical_critical_attention(const OpinionParams& p) {
  double lo = 0.0, hi = 10.0 * critical_attention(p) + 1.0;
  for (int it = 0; it < 30; ++it) {
    const double mid = 0.5 * (lo + hi);
    (neutral_unstable(p, mid) ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(Opinion, PitchforkSitsAtTheCriticalAttention) {
  for (const OpinionParams& p :
       {params(1, 1, 1), params(3, 1, 4), params(2, 0.5, 1.5), params(1, 1, -2)}) {
    const double expected = p.damping / (p.self_weight + std::abs(p.other_weight));
    EXPECT_DOUBLE_EQ(critical_attention(p), expected);
    EXPECT_NEAR(numerical_critical_attention(p), expected, 5e-3 * expected)
        << "d=" << p.damping << " a=" << p.self_weight << " gamma=" << p.other_weight;
  }
  EXPECT_DOUBLE_EQ(critical_attention(params(1, 1, 1)), 0.5);  // the paper's Fig. 4
}

TEST(Opinion, NeutralStableBelowAndUnstableAboveCritical) {
  const OpinionParams p = params(3, 1, 4);  // the paper's gains: u* = 0.6
  const double u_star = critical_attention(p);
  EXPECT_FALSE(neutral_unstable(p, 0.9 * u_star));
  EXPECT_TRUE(neutral_unstable(p, 1.1 * u_star));
  const Pair z = evolve(p, 0.5 * u_star, {0.3, -0.2}, 20.0);
  EXPECT_LT(std::abs(z.z1) + std::abs(z.z2), 1e-6);
}

TEST(Opinion, PositiveCouplingAgreesNegativeDisagrees) {
  const OpinionParams agree = params(3, 1, 4), disagree = params(3, 1, -4);
  // Starting with opposite small opinions, gamma > 0 still ends in agreement.
  for (const Pair start : {Pair{1e-3, -0.5e-3}, Pair{-1e-3, 0.4e-3}, Pair{2e-4, 1e-4}}) {
    const Pair z = evolve(agree, 20.0, start, 10.0);  // blocking: u = k1 / k2 = 20
    EXPECT_GT(z.z1 * z.z2, 0.0);
    EXPECT_GT(std::abs(z.z1), 1.0);
    EXPECT_EQ(z.z1 > 0, start.z1 + start.z2 > 0);  // the larger opinion wins
    const Pair w = evolve(disagree, 20.0, start, 10.0);
    EXPECT_LT(w.z1 * w.z2, 0.0);
  }
}

TEST(Opinion, AttentionFollowsE9) {
  OpinionParams p;  // k1 = 2, k2 = 0.1
  EXPECT_EQ(attention(p, false, 0.0), 0.0);                 // cruising
  EXPECT_DOUBLE_EQ(attention(p, true, 0.0), 20.0);          // blocking: k1 / k2
  EXPECT_DOUBLE_EQ(attention(p, true, -0.4), 2.0 / 0.5);    // avoiding
  EXPECT_GT(attention(p, true, 0.0), critical_attention(p));  // blocking starts the fork
}

TEST(Opinion, GuidedHeadingGoesPerpendicularToTheBearing) {
  const double desired = 0.3, bearing = 0.1;
  EXPECT_DOUBLE_EQ(guided_heading(desired, bearing, 0.0), desired);
  EXPECT_NEAR(guided_heading(desired, bearing, 1.0), bearing + M_PI / 2, 1e-12);
  EXPECT_NEAR(guided_heading(desired, bearing, -1.0), bearing - M_PI / 2, 1e-12);
}

TEST(Opinion, EstimateAndLowPass) {
  EXPECT_NEAR(estimated_opinion(1.0, 0.5), 0.5, 1e-15);
  EXPECT_NEAR(estimated_opinion(3.0, -3.0), 6.0 - 2 * M_PI, 1e-12);
  EXPECT_EQ(low_pass(0.2, 0.7, low_pass_gain(0.0, 0.01)), 0.7);  // tau = 0: raw
  const double g = low_pass_gain(0.1, 0.01);
  EXPECT_NEAR(g, 1.0 - std::exp(-0.1), 1e-15);
  double f = 0.0;
  for (int k = 0; k < 10; ++k) f = low_pass(f, 1.0, g);  // one time constant
  EXPECT_NEAR(f, 1.0 - std::exp(-1.0), 1e-12);
}

}  // namespace
}  // namespace sidestep
