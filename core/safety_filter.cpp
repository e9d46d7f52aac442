#include "safety_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace sidestep {

double barrier(Vec2 p_i, Vec2 p_j, double radius) {
  const double dx = p_i[0] - p_j[0], dy = p_i[1] - p_j[1];
  return dx * dx + dy * dy - radius * radius;
}

double cbf_condition(Vec2 p_i, Vec2 p_j, double theta, double speed, double radius,
                     double alpha) {
  const SinCos u = batch_sincos_one(theta);
  return cbf_condition_toward(barrier(p_i, p_j, radius), p_i[0] - p_j[0], p_i[1] - p_j[1],
                              u.cos, u.sin, speed, alpha);
}

UnsafeArc unsafe_arc(Vec2 p_i, Vec2 p_j, double speed, double radius, double alpha) {
  const double dist = std::hypot(p_j[0] - p_i[0], p_j[1] - p_i[1]);
  return unsafe_arc_from(batch_atan2_one(p_j[1] - p_i[1], p_j[0] - p_i[0]), dist,
                         barrier(p_i, p_j, radius), speed, alpha);
}

static bool inside_any(std::span<const UnsafeArc> arcs, double theta) {
  return std::any_of(arcs.begin(), arcs.end(),
                     [theta](const UnsafeArc& a) { return inside(a, theta); });
}

// A threat's barrier a step ahead as a function of the heading, h - amplitude
// cos(theta - bearing) in m^2, read off its arc: the least-violating heading's terms.
struct BarrierAhead {
  double bearing = 0.0;    // rad
  double h = 0.0;          // m^2, E4 now
  double amplitude = 0.0;  // m^2, 2 tau v d
};

// E6 solved for d: alpha d^2 - 4 v cos(Delta) d - alpha r^2 = 0, its positive root. An
// arc that E6's clamp made the whole circle (the threat nearer than the root at
// cos(Delta) = -1) reads as that root: its h a little less negative than the truth.
static BarrierAhead barrier_ahead(const UnsafeArc& arc, const Lookahead& ahead) {
  const double c = batch_cos_one(arc.half_width), v = ahead.speed, a = ahead.alpha;
  const double r = ahead.radius;
  const double d = (2.0 * v * c + std::sqrt(4.0 * v * v * c * c + a * a * r * r)) / a;
  return {arc.bearing, d * d - r * r, 2.0 * ahead.horizon * v * d};
}

// The least barrier a step ahead over the threats, heading theta (m^2).
static double least_ahead(std::span<const BarrierAhead> threats, double theta) {
  double m = std::numeric_limits<double>::infinity();
  for (const BarrierAhead& t : threats)
    m = std::min(m, t.h - t.amplitude * batch_cos_one(theta - t.bearing));
  return m;
}

// The maximum of the least barrier (a minimum of sinusoids, 1-D) lies where one of
// them peaks (theta = bearing + pi, straight away from that threat) or where two
// cross: A_a cos(theta - b_a) - A_b cos(theta - b_b) = h_a - h_b, which is
// R cos(theta - psi) = h_a - h_b with (R cos psi, R sin psi) = (A_a cos b_a - A_b cos b_b,
// A_a sin b_a - A_b sin b_b). Checking those O(k^2) candidates is exact (up to
// rounding) and needs no grid.
static double least_violating(std::span<const UnsafeArc> arcs, double theta_nom,
                              const Lookahead& ahead) {
  constexpr std::size_t kOnStack = 16;  // a covered circle rarely has more threats
  BarrierAhead on_stack[kOnStack];
  std::vector<BarrierAhead> on_heap(arcs.size() > kOnStack ? arcs.size() : 0);
  const std::span<BarrierAhead> threats(arcs.size() > kOnStack ? on_heap.data() : on_stack,
                                        arcs.size());
  for (std::size_t k = 0; k < arcs.size(); ++k) threats[k] = barrier_ahead(arcs[k], ahead);
  double best = theta_nom, best_m = least_ahead(threats, theta_nom);
  auto consider = [&](double th) {
    const double m = least_ahead(threats, th);
    if (m > best_m) best_m = m, best = th;
  };
  for (std::size_t a = 0; a < threats.size(); ++a) {
    consider(threats[a].bearing + kPi);
    const SinCos ua = batch_sincos_one(threats[a].bearing);
    for (std::size_t b = a + 1; b < threats.size(); ++b) {
      const SinCos ub = batch_sincos_one(threats[b].bearing);
      const double aa = threats[a].amplitude, ab = threats[b].amplitude;
      const double px = aa * ua.cos - ab * ub.cos, py = aa * ua.sin - ab * ub.sin;
      const double r = std::hypot(px, py);
      const double c = threats[a].h - threats[b].h;
      if (r <= 0.0 || std::abs(c) > r) continue;
      const double psi = batch_atan2_one(py, px), off = batch_acos_one(c / r);
      consider(psi + off), consider(psi - off);
    }
  }
  return wrap(best);
}

FilterResult filter_union(std::span<const UnsafeArc> arcs, double theta_nom,
                          const Lookahead& ahead) {
  if (!inside_any(arcs, theta_nom)) return {theta_nom, false, true};
  // The nearest safe heading is an arc end that no other arc covers. An end is not
  // tested against its own arc: rounding in wrap() can put it a hair inside. Whether
  // an end is covered (O(k) each) is asked only of an end nearer than the best so far.
  bool found = false;
  double best = 0.0, best_dist = 0.0, best_signed = 0.0;
  for (std::size_t k = 0; k < arcs.size(); ++k) {
    const UnsafeArc& a = arcs[k];
    if (a.half_width <= 0.0) continue;
    for (double side : {+1.0, -1.0}) {
      const double c = wrap(a.bearing + side * a.half_width);
      const double signed_dist = wrap(c - theta_nom);
      const double dist = std::abs(signed_dist);
      if (found && !(dist < best_dist || (dist == best_dist && signed_dist > best_signed)))
        continue;
      bool covered = false;
      for (std::size_t other = 0; other < arcs.size() && !covered; ++other)
        covered = other != k && inside(arcs[other], c);
      if (!covered) found = true, best = c, best_dist = dist, best_signed = signed_dist;
    }
  }
  if (!found) return {least_violating(arcs, theta_nom, ahead), true, false};
  return {best, true, true};
}

std::vector<HeadingInterval> free_headings(std::span<const UnsafeArc> arcs) {
  constexpr double kTwoPi = 2.0 * kPi;
  struct Span {
    double from, to;  // rad, unwrapped, from the origin: the arc is the open (from, to)
  };
  std::vector<Span> spans;
  double origin = 0.0;  // rad, the start of the first arc: every span is measured from it
  for (const UnsafeArc& a : arcs) {
    if (!(a.half_width > 0.0)) continue;
    if (spans.empty()) origin = a.bearing - a.half_width;
    const double from = std::fmod(std::fmod(a.bearing - a.half_width - origin, kTwoPi) + kTwoPi, kTwoPi);
    spans.push_back({from, from + 2.0 * a.half_width});
  }
  if (spans.empty()) return {{-kPi, kPi}};
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) { return a.from < b.from; });
  std::vector<Span> gaps;  // closed, from the origin
  double covered_to = spans.front().to;
  for (std::size_t k = 1; k < spans.size(); ++k) {
    if (spans[k].from >= covered_to) gaps.push_back({covered_to, spans[k].from});  // = : one heading
    covered_to = std::max(covered_to, spans[k].to);
  }
  if (covered_to <= kTwoPi) gaps.push_back({covered_to, kTwoPi});  // up to the first arc's start
  // An arc that runs past a full turn covers the first gaps again.
  const double over = covered_to - kTwoPi;
  std::vector<HeadingInterval> out;
  for (const Span& g : gaps) {
    if (g.to < over) continue;
    out.push_back({wrap(origin + std::max(g.from, over)), wrap(origin + g.to)});
  }
  return out;
}

}  // namespace sidestep
