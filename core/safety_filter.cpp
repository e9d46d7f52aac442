#include "safety_filter.h"

#include <algorithm>
#include <cmath>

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

// Least normalised CBF margin over all arcs: cos(Delta_k) - cos(theta - beta_k).
static double least_margin(std::span<const UnsafeArc> arcs, double theta) {
  double m = 2.0;
  for (const UnsafeArc& a : arcs)
    m = std::min(m, batch_cos_one(a.half_width) - batch_cos_one(theta - a.bearing));
  return m;
}

// The maximum of the least margin (a minimum of sinusoids, 1-D) lies where one
// margin peaks (theta = bearing + pi, straight away from that threat) or where two
// margins cross: cos(theta - b_a) - cos(theta - b_b) = cos(D_a) - cos(D_b), which is
// R cos(theta - psi) = C with (R cos psi, R sin psi) = (cos b_a - cos b_b, sin b_a - sin b_b).
// Checking those O(k^2) candidates is exact (up to rounding) and needs no grid.
static double least_violating(std::span<const UnsafeArc> arcs, double theta_nom) {
  double best = theta_nom, best_m = least_margin(arcs, theta_nom);
  auto consider = [&](double th) {
    const double m = least_margin(arcs, th);
    if (m > best_m) best_m = m, best = th;
  };
  for (std::size_t a = 0; a < arcs.size(); ++a) {
    consider(arcs[a].bearing + kPi);
    const SinCos ua = batch_sincos_one(arcs[a].bearing);
    const double cos_half_a = batch_cos_one(arcs[a].half_width);
    for (std::size_t b = a + 1; b < arcs.size(); ++b) {
      const SinCos ub = batch_sincos_one(arcs[b].bearing);
      const double px = ua.cos - ub.cos, py = ua.sin - ub.sin;
      const double r = std::hypot(px, py);
      const double c = cos_half_a - batch_cos_one(arcs[b].half_width);
      if (r <= 0.0 || std::abs(c) > r) continue;
      const double psi = batch_atan2_one(py, px), off = batch_acos_one(c / r);
      consider(psi + off), consider(psi - off);
    }
  }
  return wrap(best);
}

FilterResult filter_union(std::span<const UnsafeArc> arcs, double theta_nom) {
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
  if (!found) return {least_violating(arcs, theta_nom), true, false};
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
