// Lemma 1: both aircraft block iff there is s in {-1, +1} with
// s wrap(theta*_1 - beta_1^2) in [0, Delta) and -s wrap(theta*_2 - beta_2^1) in [0, Delta).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/angles.h"
#include "core/safety_filter.h"

namespace sidestep {
namespace {

struct Encounter {
  Vec2 p1, p2;
  double desired1, desired2;  // rad
};

constexpr double kSpeed = 1.0, kRadius = 1.0, kAlpha = 1.0;

// Def. 1 for both: the filter changes the desired heading and beta_dot == 0, with
// the velocities the filtered headings give (E3, E7).
bool both_blocking_by_definition(const Encounter& e) {
  const UnsafeArc a1 = unsafe_arc(e.p1, e.p2, kSpeed, kRadius, kAlpha);
  const UnsafeArc a2 = unsafe_arc(e.p2, e.p1, kSpeed, kRadius, kAlpha);
  const double s1 = filter_one(a1, e.desired1), s2 = filter_one(a2, e.desired2);
  const bool active1 = s1 != e.desired1, active2 = s2 != e.desired2;
  const double rx = e.p2[0] - e.p1[0], ry = e.p2[1] - e.p1[1];
  const double vx = kSpeed * (std::cos(s2) - std::cos(s1));
  const double vy = kSpeed * (std::sin(s2) - std::sin(s1));
  const double beta_dot = (rx * vy - ry * vx) / (rx * rx + ry * ry);
  return active1 && active2 && std::abs(beta_dot) < 1e-9;
}

bool lemma_condition(const Encounter& e) {
  const UnsafeArc a1 = unsafe_arc(e.p1, e.p2, kSpeed, kRadius, kAlpha);
  const UnsafeArc a2 = unsafe_arc(e.p2, e.p1, kSpeed, kRadius, kAlpha);
  const double e1 = wrap(e.desired1 - a1.bearing), e2 = wrap(e.desired2 - a2.bearing);
  for (double s : {-1.0, 1.0}) {
    const bool first = s * e1 >= 0.0 && s * e1 < a1.half_width;
    const bool second = -s * e2 >= 0.0 && -s * e2 < a2.half_width;
    if (first && second) return true;
  }
  return false;
}

TEST(Lemma1, DefinitionEqualsConditionOnRandomStates) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int blocking = 0, active_not_blocking = 0;
  for (int n = 0; n < 20000; ++n) {
    Encounter e;
    e.p1 = {5.0 * u(rng), 5.0 * u(rng)};
    const double dir = kPi * u(rng), dist = 1.05 + 3.0 * (u(rng) + 1.0) / 2.0;
    e.p2 = {e.p1[0] + dist * std::cos(dir), e.p1[1] + dist * std::sin(dir)};
    // Desired headings near the bearings, so that the filters are often active.
    e.desired1 = wrap(dir + 1.8 * u(rng));
    e.desired2 = wrap(dir + kPi + 1.8 * u(rng));
    const bool by_def = both_blocking_by_definition(e), by_lemma = lemma_condition(e);
    ASSERT_EQ(by_def, by_lemma) << "state " << n;
    blocking += by_def;
    const UnsafeArc a1 = unsafe_arc(e.p1, e.p2, kSpeed, kRadius, kAlpha);
    const UnsafeArc a2 = unsafe_arc(e.p2, e.p1, kSpeed, kRadius, kAlpha);
    active_not_blocking += !by_def && inside(a1, e.desired1) && inside(a2, e.desired2);
  }
  // Both outcomes occur often, so the equality is not vacuous.
  EXPECT_GT(blocking, 1000);
  EXPECT_GT(active_not_blocking, 1000);
}

// Head-on with both desired headings exactly on the bearing (e1 = e2 = 0): the lemma
// allows blocking, but the explicit tie rule (bearing + Delta for both) makes them
// turn to the same side, so they swap instead of blocking.
TEST(Lemma1, TheTieRuleResolvesTheExactHeadOn) {
  const Encounter e{{-2.0, 0.0}, {2.0, 0.0}, 0.0, kPi};
  EXPECT_TRUE(lemma_condition(e));
  EXPECT_FALSE(both_blocking_by_definition(e));
}

}  // namespace
}  // namespace sidestep
