#include "opinion.h"

#include <cmath>

#include "angles.h"

namespace sidestep {

double low_pass_gain(double tau, double dt) {
  return tau > 0.0 ? 1.0 - portable_exp(-dt / tau) : 1.0;
}

double critical_attention(const OpinionParams& p) {
  return p.damping / (p.self_weight + std::abs(p.other_weight));
}

}  // namespace sidestep
