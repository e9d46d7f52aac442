// The numerical bifurcation analysis of E8 finds the pitchfork where theory puts it.
#include <gtest/gtest.h>

#include <cmath>

#include "core/bifurcation.h"
#include "core/opinion.h"

namespace sidestep {
namespace {

OpinionParams params(double d, double a, double gamma) {
  OpinionParams p;
  p.damping = d, p.self_weight = a, p.other_weight = gamma;
  return p;
}

TEST(Bifurcation, CriticalAttentionIsOneHalfForUnitGains) {
  const BifurcationDiagram d = bifurcation_diagram(params(1, 1, 1), 0.0, 1.5, 150);
  EXPECT_NEAR(d.critical_attention, 0.5, 1e-9);
  EXPECT_NEAR(d.first_branch_u, 0.5, 0.011);  // the grid step is 0.01
}

TEST(Bifurcation, CriticalAttentionMatchesTheoryForOtherGains) {
  for (const OpinionParams& p : {params(3, 1, 4), params(2, 0.5, 1.5), params(1, 0.2, -2.0),
                                 params(0.5, 2.0, 0.5)}) {
    const double theory = p.damping / (p.self_weight + std::abs(p.other_weight));
    EXPECT_NEAR(find_critical_attention(p, 0.0, 4.0 * theory), theory, 1e-9)
        << "d " << p.damping << " a " << p.self_weight << " gamma " << p.other_weight;
    EXPECT_NEAR(critical_attention(p), theory, 1e-15);  // the core's closed form agrees
  }
}

TEST(Bifurcation, BelowCriticalOnlyTheStableNeutralOpinion) {
  const std::vector<Equilibrium> e = equilibria_at(params(1, 1, 1), 0.4);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NEAR(e[0].z1, 0.0, 1e-12);
  EXPECT_TRUE(e[0].stable());
}

TEST(Bifurcation, AboveCriticalTwoStableAgreeingOpinionsAndAnUnstableZero) {
  const std::vector<Equilibrium> e = equilibria_at(params(1, 1, 1), 1.0);
  ASSERT_EQ(e.size(), 3u);
  EXPECT_TRUE(e[0].stable());   // both negative: agree on one side
  EXPECT_LT(e[0].z1, 0.0);
  EXPECT_NEAR(e[0].z1, e[0].z2, 1e-9);
  EXPECT_FALSE(e[1].stable());  // the neutral opinion
  EXPECT_NEAR(e[1].z1, 0.0, 1e-9);
  EXPECT_TRUE(e[2].stable());
  EXPECT_GT(e[2].z1, 0.0);
  // Each is a root of E8: z = u tanh(a z + gamma z) / d with u = 1.
  EXPECT_NEAR(e[2].z1, std::tanh(2.0 * e[2].z1), 1e-10);
}

TEST(Bifurcation, NegativeGammaSplitsIntoDisagreement) {
  const std::vector<Equilibrium> e = equilibria_at(params(1, 1, -1), 1.0);
  int stable_opposite = 0;
  for (const Equilibrium& q : e) stable_opposite += q.stable() && q.z1 * q.z2 < -1e-6;
  EXPECT_EQ(stable_opposite, 2);
}

}  // namespace
}  // namespace sidestep
