#pragma once
// The CBF safety filter (E4-E6): the closed form for one threat and the exact
// filter for several (nearest heading outside the union of unsafe arcs).
#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "angles.h"
#include "batch_math.h"
#include "params.h"

namespace sidestep {

// h = |p_i - p_j|^2 - r^2 (E4), in m^2.
double barrier(Vec2 p_i, Vec2 p_j, double radius);

// g(p_i, p_j, theta) = alpha/2 h + 2 v (p_i - p_j).[cos, sin] (E5), in m^2/s.
double cbf_condition(Vec2 p_i, Vec2 p_j, double theta, double speed, double radius,
                     double alpha);

// The same from known geometry: h (E4, m^2), the offset (dx, dy) = p_i - p_j (m) and
// the heading as a unit vector (ux, uy). Inline: the step evaluates it on the desired
// heading of both aircraft of every pair (E9's attention).
inline double cbf_condition_toward(double h, double dx, double dy, double ux, double uy,
                                   double speed, double alpha) {
  return 0.5 * alpha * h + 2.0 * speed * (dx * ux + dy * uy);
}

// The unsafe headings of aircraft i against j: |wrap(theta - bearing)| < half_width.
struct UnsafeArc {
  double bearing = 0.0;     // rad, beta_i^j, direction from i to j
  double half_width = 0.0;  // rad, Delta in [0, pi]; > pi/2 only when h < 0
};

UnsafeArc unsafe_arc(Vec2 p_i, Vec2 p_j, double speed, double radius, double alpha);

// cos(Delta) = alpha h / (4 v d) from the distance d (m), h = d^2 - r^2 (m^2), the
// speed v (m/s) and alpha (1/s), clamped to [-1, 1] so that h < 0 gives Delta > pi/2
// instead of NaN; coincident aircraft: -1 (every heading is unsafe). Its acos is the
// half-width: 0 for 1, an empty arc (the step takes the acos of many in one batch).
inline double half_width_cos(double distance, double h, double speed, double alpha) {
  const double c = distance > 0.0 ? alpha * h / (4.0 * speed * distance) : -1.0;
  return std::clamp(c, -1.0, 1.0);
}

// The same from known geometry: bearing (rad), distance (m) and h = distance^2 - r^2.
inline UnsafeArc unsafe_arc_from(double bearing, double distance, double h, double speed,
                                 double alpha) {
  return {bearing, batch_acos_one(half_width_cos(distance, h, speed, alpha))};
}

// E6 for one arc. Tie (theta_nom exactly on the bearing): the + side, bearing + Delta.
inline double filter_one(const UnsafeArc& arc, double theta_nom) {
  const double e = wrap(theta_nom - arc.bearing);
  if (arc.half_width <= 0.0 || std::abs(e) >= arc.half_width) return theta_nom;
  return e >= 0.0 ? wrap(arc.bearing + arc.half_width) : wrap(arc.bearing - arc.half_width);
}

// What the least-violating heading needs, besides the aircraft's speed, to read each
// threat's barrier off its arc: E6's cos(Delta) = alpha h / (4 v d) with h = d^2 - r^2
// gives the distance d back, so the arcs alone carry it. horizon: how far ahead the
// barriers are judged, the step.
struct Lookahead {
  double alpha = 1.0;     // 1/s, the CBF gain the arcs were made with (model.cbf_alpha)
  double radius = 1.0;    // m, r of E4
  double horizon = 0.01;  // s, tau (sim.dt)
};

struct FilterResult {
  double heading = 0.0;   // rad, the safe heading
  bool active = false;    // the nominal heading was unsafe and was changed
  bool feasible = true;   // false: the arcs cover the whole circle
};

// The nearest heading to theta_nom outside the union of the open arcs: theta_nom
// without arcs, filter_one with one. Ties between two equally near candidates go to
// the counter-clockwise one. If the arcs cover the circle, returns the least-violating
// heading. Among the headings that keep every barrier a step ahead, h_k - 2 tau v d_k
// cos(theta - bearing_k) (E4 moved on by the aircraft's own velocity for tau; E5's
// margin at the gain 2 / tau, times tau), at 0 or more, it is the one that maximises the
// least normalised margin min_k cos(Delta_k) - cos(theta - bearing_k); if no heading
// keeps them all, the one that maximises the least barrier a step ahead, so the threat
// about to be lost comes first. None and one arc (most aircraft of a step) go to the
// inline filter_few, two or more to filter_union. speed: the aircraft's (m/s), the v its
// arcs were made with.
FilterResult filter_union(std::span<const UnsafeArc> arcs, double theta_nom,
                          const Lookahead& ahead, double speed);
inline FilterResult filter_few(std::span<const UnsafeArc> arcs, double theta_nom) {
  const double th = arcs.empty() ? theta_nom : filter_one(arcs[0], theta_nom);
  return {th, th != theta_nom, true};
}
inline FilterResult filter_many(std::span<const UnsafeArc> arcs, double theta_nom,
                                const Lookahead& ahead, double speed) {
  return arcs.size() > 1 ? filter_union(arcs, theta_nom, ahead, speed) : filter_few(arcs, theta_nom);
}

// The headings outside every arc, as closed intervals running counter-clockwise from
// `from` to `to` (rad, in [-pi, pi); from == to is one heading), counter-clockwise from
// where the first non-empty arc starts; none when the arcs cover the circle, and
// {-pi, pi} (every heading) when no arc is non-empty. For reading a crowd
// (sidestep inspect): the filter itself needs only the nearest free heading.
struct HeadingInterval {
  double from = 0.0, to = 0.0;  // rad
};
std::vector<HeadingInterval> free_headings(std::span<const UnsafeArc> arcs);

// Strictly inside the open arc (the filter's boundary headings are safe).
inline bool inside(const UnsafeArc& arc, double theta) {
  return arc.half_width > 0.0 && std::abs(wrap(theta - arc.bearing)) < arc.half_width;
}

}  // namespace sidestep
