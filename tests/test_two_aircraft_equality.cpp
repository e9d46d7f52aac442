// With exactly two aircraft the N-aircraft step must give the two-aircraft model's
// bits: a deliberately plain reference step (E1-E11 for one pair, written out here
// from the model's functions) against core's step, compared bit for bit every step,
// with either estimate (heading, rotation) and either coupling: with two aircraft the
// network's one opinion per aircraft is the pair's opinion.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/angles.h"
#include "core/batch_math.h"
#include "core/hash.h"
#include "core/opinion.h"
#include "core/rng.h"
#include "core/safety_filter.h"
#include "core/scenario_io.h"
#include "core/simulation.h"

namespace sidestep {
namespace {

struct Reference {
  double x[2], y[2], heading[2], vx[2], vy[2];
  bool arrived[2] = {false, false};
  double arrival_time[2] = {0.0, 0.0};
  double z[2] = {0.0, 0.0}, zhat[2] = {0.0, 0.0};
  bool paired = true, estimate_started = false;
  long step = 0;
};

Reference reference_start(const Scenario& s) {
  Reference r;
  for (int i = 0; i < 2; ++i) {
    const AircraftDef& a = s.aircraft[i];
    r.x[i] = a.start[0], r.y[i] = a.start[1];
    r.heading[i] = batch_atan2_one(a.target[1] - a.start[1], a.target[0] - a.start[0]);
    r.vx[i] = aircraft_speed(s, i) * batch_sincos_one(r.heading[i]).cos;
    r.vy[i] = aircraft_speed(s, i) * batch_sincos_one(r.heading[i]).sin;
  }
  return r;
}

// One step of the two-aircraft model, in the order of the equations in docs/model.md.
void reference_step(const Scenario& s, Reference& r) {
  const ModelParams& m = s.model;
  const OpinionParams& op = s.opinion;
  const double dt = s.sim.dt;
  double desired[2], ux[2], uy[2], safe[2];
  for (int i = 0; i < 2; ++i) {
    const double gx = s.aircraft[i].target[0] - r.x[i], gy = s.aircraft[i].target[1] - r.y[i];
    const double len = std::sqrt(gx * gx + gy * gy);
    desired[i] = r.arrived[i] ? r.heading[i] : batch_atan2_one(gy, gx);
    ux[i] = len > 0.0 ? gx / len : 0.0, uy[i] = len > 0.0 ? gy / len : 0.0;
  }
  const bool pair = !r.arrived[0] && !r.arrived[1];  // an arrived aircraft takes no part
  if (!pair) r.paired = false;
  double z_next[2] = {0.0, 0.0}, zhat_next[2] = {0.0, 0.0};
  if (r.paired) {
    const double rx = r.x[1] - r.x[0], ry = r.y[1] - r.y[0];
    const double d2 = rx * rx + ry * ry, d = std::sqrt(d2), h = d2 - m.radius * m.radius;
    const double beta = batch_atan2_one(ry, rx);
    const double beta_dot = (rx * (r.vy[1] - r.vy[0]) - ry * (r.vx[1] - r.vx[0])) / d2;
    const double v[2] = {aircraft_speed(s, 0), aircraft_speed(s, 1)};
    const UnsafeArc arc[2] = {unsafe_arc_from(beta, d, h, v[0], m.cbf_alpha),
                              unsafe_arc_from(wrap(beta + kPi), d, h, v[1], m.cbf_alpha)};
    double nominal[2] = {desired[0], desired[1]};
    if (op.enabled) {
      const double g0 = 0.5 * m.cbf_alpha * h - 2.0 * v[0] * (rx * ux[0] + ry * uy[0]);
      const double g1 = 0.5 * m.cbf_alpha * h + 2.0 * v[1] * (rx * ux[1] + ry * uy[1]);
      const double u[2] = {attention(op, g0 < 0.0, beta_dot), attention(op, g1 < 0.0, beta_dot)};
      const double gain = low_pass_gain(op.estimate_tau, dt);
      const double turn = rotation_estimate(beta_dot, m.blocking_rate_eps);
      const double of_heading[2] = {estimated_opinion(r.heading[1], arc[1].bearing),
                                    estimated_opinion(r.heading[0], arc[0].bearing)};
      const double w = blend_weight(r.heading[0], r.heading[1]);
      double raw[2];
      for (int i = 0; i < 2; ++i)
        raw[i] = op.estimate == Estimate::heading    ? of_heading[i]
                 : op.estimate == Estimate::rotation ? turn
                                                     : w * of_heading[i] + (1.0 - w) * turn;
      for (int i = 0; i < 2; ++i) {
        zhat_next[i] = r.estimate_started ? low_pass(r.zhat[i], raw[i], gain) : raw[i];
        const double other = op.communication ? r.z[1 - i] : zhat_next[i];
        z_next[i] = r.z[i] + dt * opinion_rate(op, r.z[i], other, u[i], s.aircraft[i].bias);
        nominal[i] = guided_heading(desired[i], arc[i].bearing, batch_tanh_one(op.kz * r.z[i]));
      }
    }
    for (int i = 0; i < 2; ++i) safe[i] = r.arrived[i] ? desired[i] : filter_one(arc[i], nominal[i]);
  } else {
    safe[0] = desired[0], safe[1] = desired[1];
  }
  for (int i = 0; i < 2; ++i) {
    if (r.arrived[i]) continue;
    double th = safe[i];
    if (std::isfinite(m.heading_gain))
      th = safe[i] + wrap(r.heading[i] - safe[i]) * portable_exp(-m.heading_gain * dt);
    if (std::isfinite(m.max_turn_rate))
      th = r.heading[i] + std::clamp(wrap(th - r.heading[i]), -m.max_turn_rate * dt,
                                     m.max_turn_rate * dt);
    const double sd = m.noise_std * (m.noise_per_sqrt_time ? std::sqrt(dt) : 1.0);
    if (sd > 0.0)
      th += sd * standard_normal(stream_key(s.sim.seed, i), static_cast<std::uint64_t>(r.step));
    th = wrap(th);
    const double v = aircraft_speed(s, i);
    const SinCos sc = batch_sincos_one(th);
    r.heading[i] = th, r.vx[i] = v * sc.cos, r.vy[i] = v * sc.sin;
    r.x[i] += dt * r.vx[i], r.y[i] += dt * r.vy[i];
    const double gx = s.aircraft[i].target[0] - r.x[i], gy = s.aircraft[i].target[1] - r.y[i];
    if (gx * gx + gy * gy <= m.goal_tolerance * m.goal_tolerance)
      r.arrived[i] = true, r.arrival_time[i] = static_cast<double>(r.step + 1) * dt;
  }
  if (r.paired) {
    for (int i = 0; i < 2; ++i) r.z[i] = z_next[i], r.zhat[i] = zhat_next[i];
    r.estimate_started = op.enabled;
  }
  ++r.step;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Steps both until the run is over and reports the first difference.
void expect_equal_runs(const Scenario& s, int threads) {
  State st = initial_state(s);
  StepWork work(threads);
  Reference r = reference_start(s);
  const long steps = static_cast<long>(std::ceil(s.sim.duration / s.sim.dt - 1e-9));
  for (long k = 0; k < steps && !all_arrived(st); ++k) {
    step(s, st, work);
    reference_step(s, r);
    for (int i = 0; i < 2; ++i) {
      ASSERT_TRUE(same_bits(st.x[i], r.x[i]) && same_bits(st.y[i], r.y[i]) &&
                  same_bits(st.heading[i], r.heading[i]) && (st.arrived[i] != 0) == r.arrived[i])
          << s.name << " seed " << s.sim.seed << ": aircraft " << i << " differs at step " << k;
    }
    if (!st.pairs.empty()) {
      ASSERT_TRUE(r.paired);
      const bool network = uses_aircraft_opinions(s.opinion);  // else the pair holds them
      for (int i = 0; i < 2; ++i) {
        const double z = network ? st.opinion[static_cast<std::size_t>(i)] : st.pairs[0].z[i];
        ASSERT_TRUE(same_bits(z, r.z[i]) && same_bits(st.pairs[0].zhat[i], r.zhat[i]))
            << s.name << " seed " << s.sim.seed << ": opinion " << i << " differs at step " << k;
      }
    }
  }
  EXPECT_TRUE(all_arrived(st) || st.step == steps);
}

Scenario load(const std::string& file, const std::vector<std::string>& overrides) {
  const ScenarioLoad l = load_scenario_file(std::string(SIDESTEP_SCENARIOS) + "/" + file, overrides);
  EXPECT_TRUE(l.ok()) << l.error;
  return l.scenario;
}

TEST(TwoAircraftEquality, ScenariosMatchThePlainReferenceBitForBit) {
  for (const char* file : {"symmetric.toml", "blocking.toml", "biased.toml"})
    for (int seed : {1, 2})
      for (const char* mode : {"opinion.enabled=true", "opinion.enabled=false",
                               "opinion.communication=true"})
        for (const char* estimate : {"opinion.estimate=heading", "opinion.estimate=rotation",
                                     "opinion.estimate=blend"})
          for (const char* coupling : {"opinion.coupling=pair", "opinion.coupling=network"})
            expect_equal_runs(
                load(file, {"sim.seed=" + std::to_string(seed), mode, estimate, coupling}), 1);
}

TEST(TwoAircraftEquality, HeadingLagTurnLimitAndThreadsMatchToo) {
  expect_equal_runs(load("blocking.toml", {"model.heading_gain=5", "model.max_turn_rate=1"}), 1);
  expect_equal_runs(load("symmetric.toml", {"sim.seed=5"}), 3);
  expect_equal_runs(load("symmetric.toml", {"sim.seed=5", "opinion.coupling=network"}), 3);
}

// The state hash after a whole run, step against reference, as the one number that
// pins the two-aircraft results (the hash covers positions, headings and opinions).
TEST(TwoAircraftEquality, FinalStateHashesAgree) {
  const Scenario s = load("symmetric.toml", {"sim.seed=3"});
  State st = initial_state(s);
  StepWork work;
  Reference r = reference_start(s);
  for (int k = 0; k < 2500; ++k) step(s, st, work), reference_step(s, r);
  State mirror = st;
  for (int i = 0; i < 2; ++i) {
    mirror.x[i] = r.x[i], mirror.y[i] = r.y[i], mirror.heading[i] = r.heading[i];
    mirror.vx[i] = r.vx[i], mirror.vy[i] = r.vy[i];
    mirror.pairs[0].z[i] = r.z[i], mirror.pairs[0].zhat[i] = r.zhat[i];
  }
  EXPECT_EQ(state_hash(st), state_hash(mirror));
}

}  // namespace
}  // namespace sidestep
