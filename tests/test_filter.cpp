// The closed-form safety filter (E6) equals a brute-force minimisation of
// (theta - theta_nom)^2 subject to g >= 0 (E5), on thousands of random states.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "core/angles.h"
#include "core/batch_math.h"
#include "core/safety_filter.h"

namespace sidestep {
namespace {

constexpr int kGrid = 50000;  // headings tried by the brute force (0.007 degree apart)
constexpr double kStep = 2.0 * kPi / kGrid;

struct Case {
  Vec2 pi, pj;
  double theta_nom, speed, radius, alpha;
};

// The nearest feasible heading on a fine grid, or nullopt if none is feasible.
std::optional<double> brute_force(const Case& c) {
  std::optional<double> best;
  double best_dist = kInf;
  for (int k = 0; k < kGrid; ++k) {
    const double th = -kPi + k * kStep;
    if (cbf_condition(c.pi, c.pj, th, c.speed, c.radius, c.alpha) < 0.0) continue;
    const double d = std::abs(wrap(th - c.theta_nom));
    if (d < best_dist) best_dist = d, best = th;
  }
  return best;
}

Case random_case(std::mt19937_64& rng, bool inside_radius) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Case c;
  c.radius = 0.5 + 1.5 * (u(rng) + 1.0) / 2.0;
  c.speed = 0.5 + (u(rng) + 1.0);
  c.alpha = 0.2 + 2.0 * (u(rng) + 1.0) / 2.0;
  c.pi = {10.0 * u(rng), 10.0 * u(rng)};
  const double dir = kPi * u(rng);
  // Mostly distances where the filter may act; some inside the radius (h < 0).
  const double dist = inside_radius ? c.radius * (0.6 + 0.4 * (u(rng) + 1.0) / 2.0)
                                    : c.radius * (1.0 + 4.0 * (u(rng) + 1.0) / 2.0);
  c.pj = {c.pi[0] + dist * std::cos(dir), c.pi[1] + dist * std::sin(dir)};
  c.theta_nom = kPi * u(rng);
  return c;
}

void expect_matches_brute_force(const Case& c) {
  const UnsafeArc arc = unsafe_arc(c.pi, c.pj, c.speed, c.radius, c.alpha);
  const double closed = filter_one(arc, c.theta_nom);
  ASSERT_TRUE(std::isfinite(closed));
  const std::optional<double> brute = brute_force(c);
  if (!brute) {
    // Infeasible (deep inside the radius): the closed form takes the least-violating
    // heading, straight away from the other aircraft.
    EXPECT_NEAR(std::abs(wrap(closed - arc.bearing)), kPi, 1e-9);
    return;
  }
  // Same cost within the grid step, and the closed form is feasible.
  const double closed_cost = std::abs(wrap(closed - c.theta_nom));
  const double brute_cost = std::abs(wrap(*brute - c.theta_nom));
  EXPECT_NEAR(closed_cost, brute_cost, 2.0 * kStep);
  const double scale = c.speed * std::hypot(c.pj[0] - c.pi[0], c.pj[1] - c.pi[1]);
  EXPECT_GE(cbf_condition(c.pi, c.pj, closed, c.speed, c.radius, c.alpha), -1e-9 * scale);
  // The minimiser is unique except on a tie, where both ends are equally near.
  if (std::abs(wrap(c.theta_nom - arc.bearing)) > 4.0 * kStep) {
    EXPECT_NEAR(wrap(closed - *brute), 0.0, 2.0 * kStep);
  }
}

TEST(SafetyFilter, ClosedFormEqualsBruteForce) {
  std::mt19937_64 rng(7);
  for (int n = 0; n < 1500; ++n) expect_matches_brute_force(random_case(rng, false));
}

TEST(SafetyFilter, ClosedFormEqualsBruteForceInsideTheRadius) {
  std::mt19937_64 rng(8);
  for (int n = 0; n < 500; ++n) expect_matches_brute_force(random_case(rng, true));
}

TEST(SafetyFilter, TieOnTheBearingTakesThePositiveSide) {
  std::mt19937_64 rng(9);
  for (int n = 0; n < 500; ++n) {
    Case c = random_case(rng, n % 4 == 0);
    const UnsafeArc arc = unsafe_arc(c.pi, c.pj, c.speed, c.radius, c.alpha);
    if (arc.half_width <= 0.0) continue;
    c.theta_nom = arc.bearing;  // e == 0: flying straight at the other aircraft
    const double closed = filter_one(arc, c.theta_nom);
    EXPECT_NEAR(wrap(closed - (arc.bearing + arc.half_width)), 0.0, 1e-12);
    expect_matches_brute_force(c);
  }
}

TEST(SafetyFilter, InsideTheRadiusWidensTheArcBeyondAQuarterTurn) {
  const UnsafeArc arc = unsafe_arc({0, 0}, {0.8, 0}, 1.0, 1.0, 1.0);
  EXPECT_GT(arc.half_width, kPi / 2);
  EXPECT_LE(arc.half_width, kPi);
  const UnsafeArc coincident = unsafe_arc({1, 1}, {1, 1}, 1.0, 1.0, 1.0);
  EXPECT_DOUBLE_EQ(coincident.half_width, kPi);
  EXPECT_TRUE(std::isfinite(filter_one(coincident, 0.3)));
}

// The step evaluates E5 through cbf_condition_toward on unit vectors; on (cos, sin)
// it is cbf_condition bit for bit, and its sign says whether the heading is unsafe.
TEST(SafetyFilter, CbfConditionFromGeometryIsE5) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  for (int n = 0; n < 1000; ++n) {
    const Case c = random_case(rng, n % 5 == 0);
    const double th = heading(rng);
    const double g = cbf_condition_toward(barrier(c.pi, c.pj, c.radius), c.pi[0] - c.pj[0],
                                          c.pi[1] - c.pj[1], batch_sincos_one(th).cos, batch_sincos_one(th).sin,
                                          c.speed, c.alpha);
    EXPECT_EQ(g, cbf_condition(c.pi, c.pj, th, c.speed, c.radius, c.alpha));
    const UnsafeArc arc = unsafe_arc(c.pi, c.pj, c.speed, c.radius, c.alpha);
    const double margin = std::abs(std::abs(wrap(th - arc.bearing)) - arc.half_width);
    if (margin > 1e-9) {
      EXPECT_EQ(g < 0.0, inside(arc, th)) << n;
    }
  }
}

TEST(SafetyFilter, FarApartTheFilterIsInactive) {
  const UnsafeArc arc = unsafe_arc({0, 0}, {100, 0}, 1.0, 1.0, 1.0);
  EXPECT_EQ(arc.half_width, 0.0);
  EXPECT_EQ(filter_one(arc, 0.0), 0.0);  // straight at it, but far: no correction
}

TEST(SafetyFilter, FilterManyWithOneArcIsTheClosedForm) {
  std::mt19937_64 rng(10);
  for (int n = 0; n < 1000; ++n) {
    const Case c = random_case(rng, n % 5 == 0);
    const UnsafeArc arc = unsafe_arc(c.pi, c.pj, c.speed, c.radius, c.alpha);
    const FilterResult f = filter_many(std::span<const UnsafeArc>(&arc, 1), c.theta_nom, Lookahead{}, c.speed);
    EXPECT_EQ(f.heading, filter_one(arc, c.theta_nom));
    EXPECT_EQ(f.active, inside(arc, c.theta_nom));
  }
}

TEST(SafetyFilter, FilterManyWithoutArcsKeepsTheNominalHeading) {
  for (double th : {-kPi, -1.0, 0.0, 2.5}) {
    const FilterResult f = filter_many({}, th, Lookahead{}, 1.0);
    EXPECT_EQ(f.heading, th);
    EXPECT_FALSE(f.active);
    EXPECT_TRUE(f.feasible);
  }
}

TEST(Angles, WrapMapsIntoHalfOpenInterval) {
  for (double a : {-1e3, -7.0, -kPi, -1.0, 0.0, 1.0, kPi, 7.0, 1e3}) {
    const double w = wrap(a);
    EXPECT_GE(w, -kPi);
    EXPECT_LT(w, kPi);
    EXPECT_NEAR(std::remainder(w - a, 2.0 * kPi), 0.0, 1e-9);
  }
  EXPECT_DOUBLE_EQ(wrap(kPi), -kPi);
}

// The fast paths of wrap are the paper's fmod formula bit for bit, on both sides of
// every branch boundary and on random angles of a few turns.
TEST(Angles, WrapFastPathsAreTheFmodFormulaBitForBit) {
  const auto by_fmod = [](double a) {
    double m = std::fmod(a + kPi, 2.0 * kPi);
    if (m < 0.0) m += 2.0 * kPi;
    return m - kPi;
  };
  std::vector<double> angles;
  constexpr double kHuge = 1e300;
  for (double edge : {-5.0 * kPi, -3.0 * kPi, -kPi, kPi, 3.0 * kPi}) {
    double up = edge, down = edge;
    for (int k = 0; k < 8; ++k, up = std::nextafter(up, kHuge), down = std::nextafter(down, -kHuge))
      angles.push_back(up), angles.push_back(down);
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> turns(-6.0 * kPi, 6.0 * kPi);
  for (int k = 0; k < 100000; ++k) angles.push_back(turns(rng));
  for (double a : angles) {
    const double fast = wrap(a), slow = by_fmod(a);
    EXPECT_EQ(std::memcmp(&fast, &slow, sizeof fast), 0) << a;
  }
}

}  // namespace
}  // namespace sidestep
