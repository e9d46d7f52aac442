// filter_union asks which arcs cover a heading two arcs at a time on SSE2 (core/
// safety_filter.cpp, ArcLanes) where the bearings and the nominal lie in [-pi, pi], and one
// at a time through inside() elsewhere. Either way the answer must be the rule written out
// with inside(): the nearest arc end no other arc covers (ties counter-clockwise, then the
// first in arc order), to the bit, or infeasible where every end is covered.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/angles.h"
#include "core/rng.h"
#include "core/safety_filter.h"
#include "random_draws.h"

namespace sidestep {
namespace {

struct Plain {
  bool feasible;
  double heading;  // rad, when feasible
};

Plain plain_nearest_free_end(const std::vector<UnsafeArc>& arcs, double nominal) {
  bool inside_some = false;
  for (const UnsafeArc& a : arcs) inside_some = inside_some || inside(a, nominal);
  if (!inside_some) return {true, nominal};
  bool found = false;
  double best = 0.0, best_dist = 0.0, best_signed = 0.0;
  for (std::size_t k = 0; k < arcs.size(); ++k) {
    if (arcs[k].half_width <= 0.0) continue;
    for (double side : {+1.0, -1.0}) {
      const double c = wrap(arcs[k].bearing + side * arcs[k].half_width);
      bool covered = false;
      for (std::size_t j = 0; j < arcs.size(); ++j) covered = covered || (j != k && inside(arcs[j], c));
      if (covered) continue;
      const double signed_dist = wrap(c - nominal), dist = std::abs(signed_dist);
      if (!found || dist < best_dist || (dist == best_dist && signed_dist > best_signed))
        found = true, best = c, best_dist = dist, best_signed = signed_dist;
    }
  }
  return {found, best};
}

// Bearings on the whole circle, pi and -pi themselves among them, some arcs empty, some
// sharing an end with another (where rounding decides), widths up to pi.
std::vector<UnsafeArc> arcs_of(Random& r, int count) {
  std::vector<UnsafeArc> arcs;
  for (int k = 0; k < count; ++k) {
    const double u = r.uniform();
    const double bearing = u < 0.05 ? kPi : u < 0.1 ? -kPi : wrap(2.0 * kPi * r.uniform());
    const double w = r.uniform();
    const double half = w < 0.1 ? 0.0 : w < 0.15 ? kPi : 1.6 * r.uniform();
    arcs.push_back({bearing, half});
    if (k > 0 && r.uniform() < 0.15) {  // this arc's end where the last one's starts
      const UnsafeArc& last = arcs[arcs.size() - 2];
      arcs.back().bearing = wrap(last.bearing - last.half_width - arcs.back().half_width);
    }
  }
  return arcs;
}

TEST(FreeEndLanes, NearestFreeEndIsThePlainRuleToTheBit) {
  Random r{stream_key(11, 3)};
  int feasible = 0, covered = 0, moved = 0, outside_turn = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const std::vector<UnsafeArc> arcs = arcs_of(r, 2 + static_cast<int>(r.uniform() * 14));
    // Nominal headings mostly in [-pi, pi] (the lanes), some beyond (one arc at a time).
    const double beyond = trial % 10 == 0 ? 2.0 * kPi * (r.uniform() - 0.5) : 0.0;
    const double nominal = (trial % 7 == 0 ? arcs[0].bearing : wrap(2.0 * kPi * r.uniform())) + beyond;
    outside_turn += std::abs(nominal) > kPi;
    const FilterResult f = filter_many(arcs, nominal, Lookahead{}, 1.0);
    const Plain p = plain_nearest_free_end(arcs, nominal);
    ASSERT_EQ(f.feasible, p.feasible) << "trial " << trial;
    if (!p.feasible) {
      ++covered;
      continue;
    }
    ++feasible;
    EXPECT_EQ(f.heading, p.heading) << "trial " << trial;  // exact, the point of the test
    moved += f.heading != nominal;
  }
  EXPECT_GT(feasible, 10000);
  EXPECT_GT(covered, 1000);
  EXPECT_GT(moved, 5000);
  EXPECT_GT(outside_turn, 500);
}

}  // namespace
}  // namespace sidestep
