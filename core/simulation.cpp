#include "simulation.h"

#include <algorithm>
#include <cmath>

#include "angles.h"
#include "opinion.h"
#include "rng.h"

namespace sidestep {

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::cruising: return "cruising";
    case Mode::avoiding: return "avoiding";
    case Mode::blocking: return "blocking";
    case Mode::arrived: return "arrived";
  }
  return "?";
}

State initial_state(const Scenario& s) {
  State st;
  const std::size_t n = s.aircraft.size();
  st.x.resize(n), st.y.resize(n), st.heading.resize(n), st.vx.resize(n), st.vy.resize(n);
  st.arrived.assign(n, 0), st.arrival_time.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const AircraftDef& a = s.aircraft[i];
    st.x[i] = a.start[0], st.y[i] = a.start[1];
    st.heading[i] = a.heading.value_or(
        std::atan2(a.target[1] - a.start[1], a.target[0] - a.start[0]));
    st.vx[i] = aircraft_speed(s, i) * std::cos(st.heading[i]);
    st.vy[i] = aircraft_speed(s, i) * std::sin(st.heading[i]);
  }
  return st;
}

bool all_arrived(const State& st) {
  return std::all_of(st.arrived.begin(), st.arrived.end(), [](auto a) { return a != 0; });
}

static void resize_work(const Scenario& s, std::size_t n, std::size_t pairs, StepWork& w) {
  if (w.noise_key.size() != n || w.noise_seed != s.sim.seed) {
    w.noise_key.resize(n);
    for (std::size_t i = 0; i < n; ++i) w.noise_key[i] = stream_key(s.sim.seed, i);
    w.noise_seed = s.sim.seed;
  }
  Commands& c = w.commands;
  if (c.desired.size() == n && w.pair.distance.size() == pairs) return;
  for (auto* v : {&c.desired, &c.nominal, &c.safe, &c.opinion, &c.attention, &w.to_target_x,
                  &w.to_target_y})
    v->resize(n);
  c.mode.resize(n), c.infeasible.resize(n);
  PairCommands& p = w.pair;
  p.arc_i.resize(pairs), p.arc_j.resize(pairs);
  for (auto* v : {&p.attention_i, &p.attention_j, &p.bearing_rate, &p.distance, &p.z_next_i,
                  &p.z_next_j, &p.zhat_next_i, &p.zhat_next_j})
    v->resize(pairs);
}

// Per aircraft, the indices of its pairs (compressed rows), in pair order.
static void index_pairs(std::size_t n, const std::vector<PairState>& pairs, StepWork& w) {
  if (w.pair_offsets.size() == n + 1 && w.indexed_pairs == w.pairs) return;  // unchanged
  w.indexed_pairs = w.pairs;
  w.pair_offsets.assign(n + 1, 0);
  for (const PairState& p : pairs) ++w.pair_offsets[p.i + 1], ++w.pair_offsets[p.j + 1];
  for (std::size_t i = 0; i < n; ++i) w.pair_offsets[i + 1] += w.pair_offsets[i];
  w.pair_index.resize(2 * pairs.size());
  std::vector<int>& fill = w.arcs_fill;
  fill.assign(w.pair_offsets.begin(), w.pair_offsets.end() - 1);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    w.pair_index[fill[pairs[k].i]++] = static_cast<int>(k);
    w.pair_index[fill[pairs[k].j]++] = static_cast<int>(k);
  }
}

// Phase 1a: geometry, attention and the next opinions of one pair.
static void command_pair(const Scenario& s, const State& st, std::size_t k, double estimate_gain,
                         StepWork& w) {
  const PairState& ps = st.pairs[k];
  const int i = ps.i, j = ps.j;
  const double vi = aircraft_speed(s, i), vj = aircraft_speed(s, j);
  const ModelParams& m = s.model;
  const OpinionParams& op = s.opinion;
  PairCommands& pc = w.pair;

  const double rx = st.x[j] - st.x[i], ry = st.y[j] - st.y[i];  // from i to j, m
  const double rvx = st.vx[j] - st.vx[i], rvy = st.vy[j] - st.vy[i];
  const double d2 = rx * rx + ry * ry;
  const double dist = std::sqrt(d2), h = d2 - m.radius * m.radius;  // E4
  const double bearing = std::atan2(ry, rx);
  pc.distance[k] = dist;
  pc.bearing_rate[k] = d2 > 0.0 ? (rx * rvy - ry * rvx) / d2 : 0.0;  // E7
  pc.arc_i[k] = unsafe_arc_from(bearing, dist, h, vi, m.cbf_alpha);
  pc.arc_j[k] = unsafe_arc_from(wrap(bearing + kPi), dist, h, vj, m.cbf_alpha);

  if (!op.enabled) {
    pc.attention_i[k] = pc.attention_j[k] = 0.0;
    pc.z_next_i[k] = pc.z_next_j[k] = 0.0;
    pc.zhat_next_i[k] = pc.zhat_next_j[k] = 0.0;
    return;
  }
  // E5 on the desired headings: g = alpha/2 h + 2 v (p_i - p_j) . direction.
  const double g_i =
      0.5 * m.cbf_alpha * h - 2.0 * vi * (rx * w.to_target_x[i] + ry * w.to_target_y[i]);
  const double g_j =
      0.5 * m.cbf_alpha * h + 2.0 * vj * (rx * w.to_target_x[j] + ry * w.to_target_y[j]);
  pc.attention_i[k] = attention(op, g_i < 0.0, pc.bearing_rate[k]);
  pc.attention_j[k] = attention(op, g_j < 0.0, pc.bearing_rate[k]);

  // E11: each reads the other's opinion from its heading relative to its bearing.
  const double raw_i = estimated_opinion(st.heading[j], pc.arc_j[k].bearing);
  const double raw_j = estimated_opinion(st.heading[i], pc.arc_i[k].bearing);
  pc.zhat_next_i[k] = ps.estimate_started ? low_pass(ps.zhat[0], raw_i, estimate_gain) : raw_i;
  pc.zhat_next_j[k] = ps.estimate_started ? low_pass(ps.zhat[1], raw_j, estimate_gain) : raw_j;

  const double dt = s.sim.dt;
  const double other_i = op.communication ? ps.z[1] : pc.zhat_next_i[k];
  const double other_j = op.communication ? ps.z[0] : pc.zhat_next_j[k];
  pc.z_next_i[k] = ps.z[0] + dt * opinion_rate(op, ps.z[0], other_i, pc.attention_i[k],
                                               s.aircraft[i].bias);
  pc.z_next_j[k] = ps.z[1] + dt * opinion_rate(op, ps.z[1], other_j, pc.attention_j[k],
                                               s.aircraft[j].bias);
}

// Phase 1b: one aircraft's nominal and safe heading and its mode. With several
// pairs, the pair with the strongest opinion |tanh(kz z)| steers the nominal heading
// (the first pair on a tie) and the filter avoids the union of all unsafe arcs.
static void command_aircraft(const Scenario& s, const State& st, std::size_t i,
                             StepWork& w) {
  Commands& c = w.commands;
  if (st.arrived[i]) {
    c.nominal[i] = c.safe[i] = c.desired[i];
    c.opinion[i] = c.attention[i] = 0.0;
    c.mode[i] = Mode::arrived, c.infeasible[i] = 0;
    return;
  }
  const OpinionParams& op = s.opinion;
  const double desired = c.desired[i];
  double nominal = desired, opinion = 0.0, strength = -1.0, att = 0.0;
  bool desired_unsafe = false, blocking = false;
  w.arcs.clear();
  for (int q = w.pair_offsets[i]; q < w.pair_offsets[i + 1]; ++q) {
    const int k = w.pair_index[q];
    const bool first = st.pairs[k].i == static_cast<int>(i);
    const UnsafeArc& arc = first ? w.pair.arc_i[k] : w.pair.arc_j[k];
    w.arcs.push_back(arc);
    if (op.enabled) {
      const double z = st.pairs[k].z[first ? 0 : 1];
      const double t = std::tanh(op.kz * z);
      if (std::abs(t) > strength) {
        strength = std::abs(t), opinion = z;
        nominal = guided_heading(desired, arc.bearing, t);
      }
      att = std::max(att, first ? w.pair.attention_i[k] : w.pair.attention_j[k]);
    }
    if (inside(arc, desired)) {
      desired_unsafe = true;
      if (std::abs(w.pair.bearing_rate[k]) < s.model.blocking_rate_eps) blocking = true;
    }
  }
  const FilterResult f = filter_many(w.arcs, nominal);
  c.nominal[i] = nominal, c.safe[i] = f.heading;
  c.opinion[i] = opinion, c.attention[i] = att;
  c.infeasible[i] = f.feasible ? 0 : 1;
  c.mode[i] = !desired_unsafe ? Mode::cruising : blocking ? Mode::blocking : Mode::avoiding;
}

// Phase 2 for one aircraft: track the safe heading (E2/E3), add noise, fly (E1).
static void integrate_aircraft(const Scenario& s, State& st, std::size_t i,
                               const StepWork& w) {
  if (st.arrived[i]) return;
  const ModelParams& m = s.model;
  const double dt = s.sim.dt;
  const double safe = w.commands.safe[i], previous = st.heading[i];
  double h = safe;
  if (std::isfinite(m.heading_gain))  // exact decay of the tracking error: no overshoot
    h = safe + wrap(previous - safe) * std::exp(-m.heading_gain * dt);
  if (std::isfinite(m.max_turn_rate)) {
    const double limit = m.max_turn_rate * dt;
    h = previous + std::clamp(wrap(h - previous), -limit, limit);
  }
  const double std_dev = m.noise_std * (m.noise_per_sqrt_time ? std::sqrt(dt) : 1.0);
  if (std_dev > 0.0)
    h += std_dev * standard_normal(w.noise_key[i], static_cast<std::uint64_t>(st.step));
  h = wrap(h);
  const double v = aircraft_speed(s, i);
  st.heading[i] = h;
  st.vx[i] = v * std::cos(h), st.vy[i] = v * std::sin(h);
  st.x[i] += dt * st.vx[i];
  st.y[i] += dt * st.vy[i];
  const Vec2 g = s.aircraft[i].target;
  const double gx = g[0] - st.x[i], gy = g[1] - st.y[i];
  if (gx * gx + gy * gy <= m.goal_tolerance * m.goal_tolerance) {
    st.arrived[i] = 1;
    st.arrival_time[i] = static_cast<double>(st.step + 1) * dt;
  }
}

void step(const Scenario& s, State& st, StepWork& w) {
  const std::size_t n = st.x.size();
  find_pairs(s, st, w.pairs);
  update_pair_states(w.pairs, st);
  const std::size_t np = st.pairs.size();
  resize_work(s, n, np, w);
  index_pairs(n, st.pairs, w);

  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 g = s.aircraft[i].target;
    const double gx = g[0] - st.x[i], gy = g[1] - st.y[i], len = std::sqrt(gx * gx + gy * gy);
    w.commands.desired[i] = st.arrived[i] ? st.heading[i] : std::atan2(gy, gx);
    w.to_target_x[i] = len > 0.0 ? gx / len : 0.0;
    w.to_target_y[i] = len > 0.0 ? gy / len : 0.0;
  }
  // Phase 1: commands from the previous state only.
  const double estimate_gain = low_pass_gain(s.opinion.estimate_tau, s.sim.dt);
  w.min_distance = kInf;
  for (std::size_t k = 0; k < np; ++k) {
    command_pair(s, st, k, estimate_gain, w);
    w.min_distance = std::min(w.min_distance, w.pair.distance[k]);
  }
  w.infeasible_count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    command_aircraft(s, st, i, w);
    w.infeasible_count += w.commands.infeasible[i];
  }
  // Phase 2: integrate.
  for (std::size_t i = 0; i < n; ++i) integrate_aircraft(s, st, i, w);
  for (std::size_t k = 0; k < np; ++k) {
    PairState& ps = st.pairs[k];
    ps.z[0] = w.pair.z_next_i[k], ps.z[1] = w.pair.z_next_j[k];
    ps.zhat[0] = w.pair.zhat_next_i[k], ps.zhat[1] = w.pair.zhat_next_j[k];
    ps.estimate_started = s.opinion.enabled;
  }
  ++st.step;
  st.time = static_cast<double>(st.step) * s.sim.dt;
}

}  // namespace sidestep
