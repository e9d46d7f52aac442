#pragma once
// Nonlinear opinion dynamics (E8), attention (E9), the opinion-guided heading (E10)
// and the communication-free estimate of the other's opinion (E11).
#include <cmath>
#include <cstddef>

#include "angles.h"
#include "batch_math.h"
#include "params.h"

namespace sidestep {

// An aircraft is in a crowd while it has this many non-empty unsafe arcs or more;
// one encounter at a time (fewer) is the paper's model (docs/model.md, "Many aircraft").
constexpr std::size_t kCrowdThreats = 2;

// The a of E8 for an aircraft with `threats` non-empty unsafe arcs: the paper's
// self_weight, or crowd_self_weight in a crowd (docs/model.md, "Many aircraft").
inline double self_weight_for(const OpinionParams& p, std::size_t threats) {
  return threats >= kCrowdThreats ? p.crowd_self_weight : p.self_weight;
}

// z_i' = -d z_i + u_i tanh(a z_i + gamma z_j + b_i) (E8), in 1/s, with a = self_weight
// (-). Inline: the step calls the small functions of this header for every pair and
// aircraft.
inline double opinion_rate(const OpinionParams& p, double self_weight, double z_self,
                           double z_other, double attention, double bias) {
  const double drive = self_weight * z_self + p.other_weight * z_other + bias;
  // Without attention the drive cannot act: 0 * tanh(x) is a zero with the sign of x,
  // so skipping tanh gives the same bits (most pairs of a crowd are out of reach).
  const double pull = attention == 0.0 && !std::isnan(drive) ? std::copysign(0.0, drive)
                                                             : attention * batch_tanh_one(drive);
  return -p.damping * z_self + pull;
}

// E8 with the paper's a (p.self_weight).
inline double opinion_rate(const OpinionParams& p, double z_self, double z_other,
                           double attention, double bias) {
  return opinion_rate(p, p.self_weight, z_self, z_other, attention, bias);
}

// u_i = k1 1[g(theta*) < 0] / (|beta_dot| + k2) (E9), in 1/s.
inline double attention(const OpinionParams& p, bool desired_unsafe, double bearing_rate) {
  return desired_unsafe ? p.k1 / (std::abs(bearing_rate) + p.k2) : 0.0;
}

// theta_n = theta* + |t| wrap(beta - theta*) + t pi/2 with t = tanh(kz z) (E10), in rad.
inline double guided_heading(double desired, double bearing, double t) {
  return desired + std::abs(t) * wrap(bearing - desired) + t * (kPi / 2.0);
}

// Keep right in a crowd: the heading E10 steers from. With two or more unsafe arcs
// (threats within the filter's reach) the desired heading turns clockwise by detour (rad,
// below pi/2, so the aircraft still closes on its target); with fewer it is unchanged,
// so one encounter at a time is the paper's model. docs/model.md, "Many aircraft".
inline double crowd_goal(double desired, std::size_t threats, double detour) {
  return threats >= kCrowdThreats && detour != 0.0 ? wrap(desired - detour) : desired;
}

// zhat_j = wrap(theta_j - beta_j^i) (E11): j's heading relative to its bearing to i.
inline double estimated_opinion(double heading_other, double bearing_other_to_self) {
  return wrap(heading_other - bearing_other_to_self);
}

// The rotation estimate of the other's opinion: -(pi/2) tanh(beta_dot / eps), with eps
// the blocking threshold (rad/s). Both pass on their left (z > 0) exactly when the line
// of sight turns clockwise (beta_dot < 0), and both aircraft see the same beta_dot, so
// their estimates agree; the heading estimate (E11) reads the other's mirror-image
// filter correction instead, which flips both opinions every step as the filter
// activates (docs/model.md, "The estimate").
inline double rotation_estimate_from_tanh(double tanh_of_ratio) {
  return -(kPi / 2.0) * tanh_of_ratio;  // the step takes the tanh of many in one batch
}
inline double rotation_estimate(double bearing_rate, double eps) {
  return rotation_estimate_from_tanh(batch_tanh_one(bearing_rate / eps));
}

// The weight of the heading estimate in the blend, (1 + cos(theta_i - theta_j)) / 2:
// 1 for aircraft flying side by side (their line of sight does not turn, so the
// rotation estimate says nothing), 0 head-on (where the heading estimate flip-flops),
// 1/2 crossing at right angles; the rotation estimate gets the rest.
inline double blend_weight_from_cos(double cos_of_gap) {
  return 0.5 * (1.0 + cos_of_gap);  // the step takes the cos of many in one batch
}
inline double blend_weight(double heading_i, double heading_j) {
  return blend_weight_from_cos(batch_cos_one(heading_i - heading_j));
}

// Network coupling keeps one opinion per aircraft in State::opinion; the filter alone
// keeps none.
inline bool uses_aircraft_opinions(const OpinionParams& p) {
  return p.enabled && p.coupling == Coupling::network;
}

// Gain of one step dt (s) of a first-order low-pass with time constant tau (s):
// 1 - exp(-dt / tau); 1 (the raw input) for tau = 0.
double low_pass_gain(double tau, double dt);

inline double low_pass(double filtered, double input, double gain) {
  return gain >= 1.0 ? input : filtered + gain * (input - filtered);
}

// Critical attention of the two-agent system at z = 0 with b = 0: u* = d / (a + |gamma|).
double critical_attention(const OpinionParams& p);

}  // namespace sidestep
