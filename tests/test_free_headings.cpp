// free_headings (core/safety_filter.h), the headings a union of open arcs leaves
// free, against a brute-force grid of headings on random arc sets, and its edge cases.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/angles.h"
#include "core/safety_filter.h"

namespace sidestep {
namespace {

// Whether theta lies in the closed interval running counter-clockwise from f.from to f.to.
bool within(const HeadingInterval& f, double theta, double slack) {
  if (f.from == -kPi && f.to == kPi) return true;  // every heading
  const double length = std::fmod(f.to - f.from + 4.0 * kPi, 2.0 * kPi);
  const double offset = std::fmod(theta - f.from + 4.0 * kPi, 2.0 * kPi);
  return offset <= length + slack || offset >= 2.0 * kPi - slack;
}

bool free_by_arcs(const std::vector<UnsafeArc>& arcs, double theta) {
  for (const UnsafeArc& a : arcs)
    if (inside(a, theta)) return false;
  return true;
}

TEST(FreeHeadings, EveryHeadingOfAGridIsFreeExactlyWhenAnIntervalHoldsIt) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> bearing(-kPi, kPi), width(0.0, 1.6), coin(0.0, 1.0);
  int covered_sets = 0, gapped_sets = 0;
  for (int set = 0; set < 2000; ++set) {
    std::vector<UnsafeArc> arcs(1 + set % 7);
    for (UnsafeArc& a : arcs) a = {bearing(rng), coin(rng) < 0.15 ? 0.0 : width(rng)};
    const std::vector<HeadingInterval> free = free_headings(arcs);
    (free.empty() ? covered_sets : gapped_sets) += 1;
    for (const HeadingInterval& f : free) {  // the ends are free up to rounding
      for (const UnsafeArc& a : arcs) {
        EXPECT_GE(std::abs(wrap(f.from - a.bearing)), a.half_width - 1e-9) << set;
        EXPECT_GE(std::abs(wrap(f.to - a.bearing)), a.half_width - 1e-9) << set;
      }
      EXPECT_GE(f.from, -kPi);
      EXPECT_LT(f.from, kPi);
    }
    constexpr int kGrid = 4000;
    for (int g = 0; g < kGrid; ++g) {
      const double theta = -kPi + 2.0 * kPi * (g + 0.5) / kGrid;
      bool held = false, near_end = false;
      for (const HeadingInterval& f : free) {
        held |= within(f, theta, 0.0);
        near_end |= std::abs(wrap(theta - f.from)) < 1e-9 || std::abs(wrap(theta - f.to)) < 1e-9;
      }
      if (!near_end) {
        ASSERT_EQ(held, free_by_arcs(arcs, theta)) << "set " << set << " theta " << theta;
      }
    }
  }
  EXPECT_GT(covered_sets, 50);  // both outcomes are exercised
  EXPECT_GT(gapped_sets, 500);
}

TEST(FreeHeadings, NoArcLeavesEveryHeadingAndAHalfCircleArcOneHeading) {
  const std::vector<HeadingInterval> all = free_headings({});
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].from, -kPi);
  EXPECT_EQ(all[0].to, kPi);
  const std::vector<UnsafeArc> empty_arcs = {{1.0, 0.0}, {-2.0, 0.0}};
  EXPECT_EQ(free_headings(empty_arcs).size(), 1u);  // empty arcs constrain nothing
  const std::vector<UnsafeArc> half = {{0.5, kPi}};  // covers all but straight away
  const std::vector<HeadingInterval> one = free_headings(half);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0].from, wrap(0.5 + kPi), 1e-12);
  EXPECT_NEAR(one[0].to, one[0].from, 1e-12);
  // Two arcs that touch leave the touching heading; one that wraps past -pi is one gap.
  const std::vector<UnsafeArc> touching = {{0.0, 0.5}, {1.0, 0.5}};
  const std::vector<HeadingInterval> two = free_headings(touching);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NEAR(two[0].from, 0.5, 1e-12);
  EXPECT_NEAR(two[0].to, 0.5, 1e-12);
  EXPECT_NEAR(two[1].from, 1.5, 1e-12);
  EXPECT_NEAR(two[1].to, -0.5, 1e-12);
  const std::vector<UnsafeArc> back = {{kPi - 0.1, 0.4}};
  const std::vector<HeadingInterval> gap = free_headings(back);
  ASSERT_EQ(gap.size(), 1u);
  EXPECT_NEAR(gap[0].from, wrap(kPi + 0.3), 1e-12);
  EXPECT_NEAR(gap[0].to, kPi - 0.5, 1e-12);
}

}  // namespace
}  // namespace sidestep
