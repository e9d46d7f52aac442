#include "opinion.h"

#include <cmath>

#include "angles.h"

namespace sidestep {

double opinion_rate(const OpinionParams& p, double z_self, double z_other, double attention,
                    double bias) {
  return -p.damping * z_self +
         attention * std::tanh(p.self_weight * z_self + p.other_weight * z_other + bias);
}

double attention(const OpinionParams& p, bool desired_unsafe, double bearing_rate) {
  return desired_unsafe ? p.k1 / (std::abs(bearing_rate) + p.k2) : 0.0;
}

double guided_heading(double desired, double bearing, double t) {
  return desired + std::abs(t) * wrap(bearing - desired) + t * (kPi / 2.0);
}

double estimated_opinion(double heading_other, double bearing_other_to_self) {
  return wrap(heading_other - bearing_other_to_self);
}

double low_pass_gain(double tau, double dt) {
  return tau > 0.0 ? 1.0 - std::exp(-dt / tau) : 1.0;
}

double critical_attention(const OpinionParams& p) {
  return p.damping / (p.self_weight + std::abs(p.other_weight));
}

}  // namespace sidestep
