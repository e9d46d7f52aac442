#pragma once
// Nonlinear opinion dynamics (E8), attention (E9), the opinion-guided heading (E10)
// and the communication-free estimate of the other's opinion (E11).
#include "params.h"

namespace sidestep {

// z_i' = -d z_i + u_i tanh(a z_i + gamma z_j + b_i) (E8), in 1/s.
double opinion_rate(const OpinionParams& p, double z_self, double z_other, double attention,
                    double bias);

// u_i = k1 1[g(theta*) < 0] / (|beta_dot| + k2) (E9), in 1/s.
double attention(const OpinionParams& p, bool desired_unsafe, double bearing_rate);

// theta_n = theta* + |t| wrap(beta - theta*) + t pi/2 with t = tanh(kz z) (E10), in rad.
double guided_heading(double desired, double bearing, double tanh_kz_z);

// zhat_j = wrap(theta_j - beta_j^i) (E11): j's heading relative to its bearing to i.
double estimated_opinion(double heading_other, double bearing_other_to_self);

// Gain of one step dt (s) of a first-order low-pass with time constant tau (s):
// 1 - exp(-dt / tau); 1 (the raw input) for tau = 0.
double low_pass_gain(double tau, double dt);

inline double low_pass(double filtered, double input, double gain) {
  return gain >= 1.0 ? input : filtered + gain * (input - filtered);
}

// Critical attention of the two-agent system at z = 0 with b = 0: u* = d / (a + |gamma|).
double critical_attention(const OpinionParams& p);

}  // namespace sidestep
