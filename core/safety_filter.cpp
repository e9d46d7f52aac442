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
  const double dx = p_i[0] - p_j[0], dy = p_i[1] - p_j[1];
  return 0.5 * alpha * barrier(p_i, p_j, radius) +
         2.0 * speed * (dx * std::cos(theta) + dy * std::sin(theta));
}

UnsafeArc unsafe_arc_from(double bearing, double distance, double h, double speed,
                          double alpha) {
  // cos(Delta) = alpha h / (4 v d), clamped to [-1, 1] so that h < 0 gives
  // Delta > pi/2 instead of NaN; coincident aircraft: every heading is unsafe.
  const double c = distance > 0.0 ? alpha * h / (4.0 * speed * distance) : -1.0;
  UnsafeArc arc;
  arc.bearing = bearing;
  arc.half_width = c >= 1.0 ? 0.0 : std::acos(std::max(c, -1.0));
  return arc;
}

UnsafeArc unsafe_arc(Vec2 p_i, Vec2 p_j, double speed, double radius, double alpha) {
  const double dist = std::hypot(p_j[0] - p_i[0], p_j[1] - p_i[1]);
  return unsafe_arc_from(std::atan2(p_j[1] - p_i[1], p_j[0] - p_i[0]), dist,
                         barrier(p_i, p_j, radius), speed, alpha);
}

double filter_one(const UnsafeArc& arc, double theta_nom) {
  const double e = wrap(theta_nom - arc.bearing);
  if (arc.half_width <= 0.0 || std::abs(e) >= arc.half_width) return theta_nom;
  return e >= 0.0 ? wrap(arc.bearing + arc.half_width) : wrap(arc.bearing - arc.half_width);
}

static bool inside_any(std::span<const UnsafeArc> arcs, double theta) {
  return std::any_of(arcs.begin(), arcs.end(),
                     [theta](const UnsafeArc& a) { return inside(a, theta); });
}

// Least normalised CBF margin over all arcs: cos(Delta_k) - cos(theta - beta_k).
static double least_margin(std::span<const UnsafeArc> arcs, double theta) {
  double m = 2.0;
  for (const UnsafeArc& a : arcs)
    m = std::min(m, std::cos(a.half_width) - std::cos(theta - a.bearing));
  return m;
}

static double least_violating(std::span<const UnsafeArc> arcs, double theta_nom) {
  constexpr int kSamples = 3600;  // 0.1 degree grid, then a golden-section polish
  double best = theta_nom, best_m = least_margin(arcs, theta_nom);
  for (int s = 0; s < kSamples; ++s) {
    const double th = -kPi + 2.0 * kPi * s / kSamples;
    const double m = least_margin(arcs, th);
    if (m > best_m) best_m = m, best = th;
  }
  double lo = best - 2.0 * kPi / kSamples, hi = best + 2.0 * kPi / kSamples;
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int it = 0; it < 40; ++it) {
    const double a = hi - ratio * (hi - lo), b = lo + ratio * (hi - lo);
    if (least_margin(arcs, a) > least_margin(arcs, b)) hi = b; else lo = a;
  }
  const double polished = 0.5 * (lo + hi);
  return wrap(least_margin(arcs, polished) > best_m ? polished : best);
}

FilterResult filter_many(std::span<const UnsafeArc> arcs, double theta_nom) {
  if (arcs.size() == 1) {
    const double th = filter_one(arcs[0], theta_nom);
    return {th, th != theta_nom, true};
  }
  if (!inside_any(arcs, theta_nom)) return {theta_nom, false, true};
  // The nearest safe heading is an arc end that no other arc covers.
  bool found = false;
  double best = 0.0, best_dist = 0.0, best_signed = 0.0;
  for (const UnsafeArc& a : arcs) {
    if (a.half_width <= 0.0) continue;
    for (double side : {+1.0, -1.0}) {
      const double c = wrap(a.bearing + side * a.half_width);
      if (inside_any(arcs, c)) continue;
      const double signed_dist = wrap(c - theta_nom);
      const double dist = std::abs(signed_dist);
      if (!found || dist < best_dist || (dist == best_dist && signed_dist > best_signed)) {
        found = true, best = c, best_dist = dist, best_signed = signed_dist;
      }
    }
  }
  if (!found) return {least_violating(arcs, theta_nom), true, false};
  return {best, true, true};
}

}  // namespace sidestep
