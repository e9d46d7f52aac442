#include "simulation.h"

#include <algorithm>
#include <cmath>

#include "angles.h"
#include "batch_math.h"
#include "cpu_lanes.h"
#include "flight.h"
#include "headroom.h"
#include "normal_batch.h"
#include "opinion.h"
#if defined(__x86_64__)
#include "pair_geometry_avx.h"
#endif
#include "rng.h"
#include "step_scratch.h"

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
    st.heading[i] = initial_heading(s, i);
    const SinCos h = batch_sincos_one(st.heading[i]);
    st.vx[i] = aircraft_speed(s, i) * h.cos;
    st.vy[i] = aircraft_speed(s, i) * h.sin;
  }
  if (uses_aircraft_opinions(s.opinion)) st.opinion.assign(n, 0.0);
  return st;
}

bool all_arrived(const State& st) {
  return std::all_of(st.arrived.begin(), st.arrived.end(), [](auto a) { return a != 0; });
}

StepScratch::StepScratch(int threads, std::vector<int> file_index_)
    : file_index(std::move(file_index_)) {
  if (threads > 1) pool = std::make_unique<ThreadPool>(threads);
}

StepWork::StepWork(int threads, std::vector<int> file_index)
    : scratch(std::make_unique<StepScratch>(threads, std::move(file_index))) {}
StepWork::~StepWork() = default;
StepWork::StepWork(StepWork&&) noexcept = default;
StepWork& StepWork::operator=(StepWork&&) noexcept = default;

namespace {

// Grain: below this many aircraft per thread a loop stays on one thread.
constexpr std::size_t kAircraftGrain = 2048;

// fn(block_begin, block_end) over [b, e) in blocks of at most `size`: a chunk's work in
// pieces whose working arrays stay in L1 (PairBlock, FlightBlock).
template <class Fn>
void for_blocks(std::size_t b, std::size_t e, std::size_t size, const Fn& fn) {
  for (std::size_t sb = b; sb < e; sb += size) fn(sb, std::min(e, sb + size));
}

// ---------------------------------------------------------------------------------
// Stage 1: who interacts. w.pair_update.pairs becomes this step's pairs, with their
// per-aircraft index; stage 3 carries over the opinions of pairs that persist.

// 0 * a is 0 for finite a and NaN otherwise, so the sum is NaN iff one is not finite.
bool all_finite(const std::vector<double>& v) {
  double zero = 0.0;
  for (double a : v) zero += 0.0 * a;
  return zero == 0.0;
}

// Fills w.found; returns whether the broad phase rebuilt its candidates. With an
// infinite sensing radius the pairs of aircraft at finite positions depend only on who
// has arrived, so they are found again only when that changes.
bool find_interacting(const Scenario& s, const State& st, StepScratch& w) {
  if (!std::isinf(s.model.sensing_radius)) {
    const long rebuilds = w.broad_phase.rebuilds();
    w.broad_phase.find_chunks(st, s.model.sensing_radius, w.pool.get(), w.found);
    return w.broad_phase.rebuilds() != rebuilds;
  }
  const bool finite = all_finite(st.x) && all_finite(st.y);
  const std::size_t n = st.x.size();
  if (finite && w.pairs_arrived == st.arrived && !w.found.begin.empty() &&
      w.found.begin.back() == n)
    return false;
  find_pairs(s, st, w.pairs);
  if (finite) w.pairs_arrived = st.arrived;
  else w.pairs_arrived.clear();
  split_pairs(w.pairs, n, chunk_count(w.pool.get(), n, kAircraftGrain), w.found);
  return false;
}

// Returns whether the broad phase rebuilt its candidates.
bool pair_up(const Scenario& s, const State& st, StepScratch& w) {
  const bool rebuilt = find_interacting(s, st, w);
  index_pairs(w.found, w.pair_offsets, w.pair_index, w.pair_update, w.pool.get());
  return rebuilt;
}

// The per-aircraft opinions exist with network coupling only (it may change between
// steps in the editor: they start from 0, as a new pair's do).
void size_opinions(const Scenario& s, State& st) {
  if (!uses_aircraft_opinions(s.opinion)) st.opinion.clear();
  else if (st.opinion.size() != st.x.size()) st.opinion.assign(st.x.size(), 0.0);
}

// Sizes the per-aircraft and per-pair arrays; refreshes what is cached per scenario.
void size_arrays(const Scenario& s, const State& st, StepScratch& w, StepOutput& out) {
  const std::size_t n = st.x.size(), pairs = w.pair_update.pairs.size();
  if (w.noise_key.size() != n || w.noise_seed != s.sim.seed) {
    w.noise_key.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      w.noise_key[i] = stream_key(
          s.sim.seed, w.file_index.empty() ? i : static_cast<std::size_t>(w.file_index[i]));
    w.noise_seed = s.sim.seed;
  }
  if (w.gain_tau != s.opinion.estimate_tau || w.gain_dt != s.sim.dt) {
    w.estimate_gain = low_pass_gain(s.opinion.estimate_tau, s.sim.dt);
    w.gain_tau = s.opinion.estimate_tau, w.gain_dt = s.sim.dt;
  }
  Commands& c = out.commands;
  PairCommands& p = out.pair;
  if (c.desired.size() == n && p.command.size() == pairs && w.pairs_next.size() == pairs) return;
  for (auto* v : {&c.desired, &c.nominal, &c.safe, &c.opinion, &c.attention, &w.to_target_x,
                  &w.to_target_y, &w.opinion_next, &w.target_x, &w.target_y, &w.speed,
                  &w.bias})
    v->resize(n);
  c.mode.resize(n), c.infeasible.resize(n), w.guided.resize(n);
  resize_pairs(p, pairs);
  resize_with_headroom(w.pairs_next, pairs), resize_with_headroom(w.pair_before, pairs);
  resize_with_headroom(w.margin_i, pairs), resize_with_headroom(w.margin_j, pairs);
}

// ---------------------------------------------------------------------------------
// Stage 2, per aircraft: the desired heading theta* and the unit vector to the target
// (and the aircraft's constants, copied for the later stages unless fix_aircraft has
// copied them once).

// Aircraft [b, e)'s constants into the scratch's arrays.
void copy_aircraft(const Scenario& s, StepScratch& w, std::size_t b, std::size_t e) {
  for (std::size_t i = b; i < e; ++i) {
    const AircraftDef& a = s.aircraft[i];
    w.target_x[i] = a.target[0], w.target_y[i] = a.target[1];
    w.speed[i] = aircraft_speed(s, i);
    w.bias[i] = a.bias, w.guided[i] = a.opinion ? 1 : 0;
  }
}

void desired_headings(const Scenario& s, const State& st, StepScratch& w, StepOutput& out) {
  for_chunks(w.pool.get(), st.x.size(), kAircraftGrain, [&](int, std::size_t b, std::size_t e) {
    if (!w.aircraft_fixed) copy_aircraft(s, w, b, e);
    for (std::size_t i = b; i < e; ++i) {  // to_target holds the offset until normalised
      w.to_target_x[i] = w.target_x[i] - st.x[i], w.to_target_y[i] = w.target_y[i] - st.y[i];
    }
    batch_atan2(w.to_target_y.data() + b, w.to_target_x.data() + b,
                out.commands.desired.data() + b, e - b);
    batch_normalise(w.to_target_x.data() + b, w.to_target_y.data() + b, e - b);
    double* const desired = out.commands.desired.data();  // an arrived aircraft: its heading
    for (std::size_t i = b; i < e; ++i) {
      const double kept = st.heading[i], computed = desired[i];
      desired[i] = st.arrived[i] ? kept : computed;
    }
  });
}

// ---------------------------------------------------------------------------------
// Stage 3, per pair, from the state before the step: geometry and unsafe arcs, then
// attention and the estimates after the step (the opinions follow in stage 4).

// Distance, bearing rate (E7) and h (E4) of pair k, q-th of its block, whose offset and
// bearing are in blk.dx, blk.dy and blk.bearing, and the arguments of the functions the
// block then evaluates in batches: the half-widths' cos (E6) and, for the estimates, the
// heading gap (blend) and beta_dot / eps (rotation). Returns whether the two speeds
// differ (the same speed gives the same half-width: one acos for both sides).
// Reordered: the aircraft are stepped in another order than the file's (StepWork's
// file_index).
template <bool Reordered>
[[gnu::always_inline]] inline bool pair_geometry(const Scenario& s, const State& st, std::size_t k,
                                                 std::size_t q, PairBlock& blk, const StepScratch& w,
                                                 PairCommands& pc) {
  const int i = w.pair_update.pairs[k].first, j = w.pair_update.pairs[k].second;
  const double vi = w.speed[i], vj = w.speed[j];
  const ModelParams& m = s.model;
  // dx, dy and bearing run from the pair's first aircraft in the file to its
  // second (from j to i when flipped): the geometry is computed that way round, as a
  // step in file order computes it, and each side takes its own. (Turning it round
  // after is not exact: x_i - x_j and -(x_j - x_i) differ in the sign of zero.)
  const int flipped = Reordered ? blk.flipped[q] : 0;
  const int ends[2] = {i, j};  // selected by index: flipped is a coin toss in a random file
  const int first = ends[flipped], second = ends[1 - flipped];
  const double rx = blk.dx[q], ry = blk.dy[q];
  const double bearings[2] = {blk.bearing[q], wrap(blk.bearing[q] + kPi)};  // first's, second's
  const double rvx = st.vx[second] - st.vx[first], rvy = st.vy[second] - st.vy[first];
  const double d2 = rx * rx + ry * ry;
  const double dist = std::sqrt(d2), h = d2 - m.radius * m.radius;  // E4
  const double rate = d2 > 0.0 ? (rx * rvy - ry * rvx) / d2 : 0.0;  // E7
  pc.aircraft[k] = {i, j};
  PairCommand& cmd = pc.command[k];
  cmd.distance = dist;
  cmd.bearing_rate = rate;
  cmd.arc[0].bearing = bearings[flipped];
  cmd.arc[1].bearing = bearings[1 - flipped];
  blk.barrier_h[q] = h;
  blk.half_width_i[q] = half_width_cos(dist, h, vi, m.cbf_alpha);
  blk.half_width_j[q] = vj == vi ? blk.half_width_i[q] : half_width_cos(dist, h, vj, m.cbf_alpha);
  blk.heading_gap_cos[q] = st.heading[first] - st.heading[second];
  blk.rate_ratio_tanh[q] = rate / m.blocking_rate_eps;
  return vj != vi;
}

// The state of a pair new this step: neutral opinions, no estimate yet.
constexpr PairState kNewPair{};

// Attention (E9, on E5 at the desired headings) and the next estimates (E11) of pair
// k, q-th of its block, from pair_geometry's results after their batches; zero without
// opinions. Its next opinions (E8) are zero here without opinions or with network
// coupling; otherwise stage 4 steps them (decide_aircraft).
template <bool Reordered>
[[gnu::always_inline]] inline void pair_opinions(const Scenario& s, const State& st, std::size_t k,
                                                 std::size_t q, const PairBlock& blk, StepScratch& w,
                                                 PairCommands& pc) {
  const OpinionParams& op = s.opinion;
  const int i = w.pair_update.pairs[k].first, j = w.pair_update.pairs[k].second;
  const int before = blk.before[q];
  const PairState& ps = before >= 0 ? st.pairs[static_cast<std::size_t>(before)] : kNewPair;
  PairState& next = w.pairs_next[k];
  PairCommand& cmd = pc.command[k];
  next.i = i, next.j = j, next.estimate_started = op.enabled;
  if (!op.enabled) {
    cmd.attention[0] = cmd.attention[1] = 0.0;
    next.z[0] = next.z[1] = next.zhat[0] = next.zhat[1] = 0.0;
    return;
  }
  const ModelParams& m = s.model;
  // From i to j: dx, dy turned round when flipped, by negation, which the file-order
  // step applies to the same value (exact, the sign of zero included).
  const double sign = Reordered ? 1.0 - 2.0 * blk.flipped[q] : 1.0;
  const double rx = Reordered ? sign * blk.dx[q] : blk.dx[q];
  const double ry = Reordered ? sign * blk.dy[q] : blk.dy[q];
  const double h = blk.barrier_h[q];
  // E5 on the desired headings (p_i - p_j is -r for i and r for j).
  const double g_i = cbf_condition_toward(h, -rx, -ry, w.to_target_x[i], w.to_target_y[i],
                                          w.speed[i], m.cbf_alpha);
  const double g_j = cbf_condition_toward(h, rx, ry, w.to_target_x[j], w.to_target_y[j],
                                          w.speed[j], m.cbf_alpha);
  if (op.coupling == Coupling::network) w.margin_i[k] = g_i, w.margin_j[k] = g_j;  // its E10 reads them
  cmd.attention[0] = attention(op, g_i < 0.0, cmd.bearing_rate);
  cmd.attention[1] = attention(op, g_j < 0.0, cmd.bearing_rate);

  // E11: each reads the other's opinion from its heading relative to its bearing, or
  // both from the turn of their line of sight (opinion.estimate).
  double raw_i = 0.0, raw_j = 0.0;
  if (op.estimate == Estimate::heading) {
    raw_i = estimated_opinion(st.heading[j], cmd.arc[1].bearing);
    raw_j = estimated_opinion(st.heading[i], cmd.arc[0].bearing);
  } else {
    raw_i = raw_j = rotation_estimate_from_tanh(blk.rate_ratio_tanh[q]);
  }
  if (op.estimate == Estimate::blend) {  // the heading estimate for aligned traffic
    const double w_head = blend_weight_from_cos(blk.heading_gap_cos[q]);
    raw_i = w_head * estimated_opinion(st.heading[j], cmd.arc[1].bearing) + (1.0 - w_head) * raw_i;
    raw_j = w_head * estimated_opinion(st.heading[i], cmd.arc[0].bearing) + (1.0 - w_head) * raw_j;
  }
  const double gain = w.estimate_gain;
  next.zhat[0] = ps.estimate_started ? low_pass(ps.zhat[0], raw_i, gain) : raw_i;
  next.zhat[1] = ps.estimate_started ? low_pass(ps.zhat[1], raw_j, gain) : raw_j;
  // The opinions themselves (E8) move in stage 4, where each aircraft knows how many
  // unsafe arcs it has (its a of E8 depends on it); until then the next state holds
  // those before the step, so that stage 4 reads and writes one record per pair side
  // (each aircraft its own side). Network coupling keeps none per pair.
  const bool per_pair = op.coupling == Coupling::pair;
  next.z[0] = per_pair ? ps.z[0] : 0.0, next.z[1] = per_pair ? ps.z[1] : 0.0;
  if (!w.guided[i]) cmd.attention[0] = 0.0;  // flies the filter alone
  if (!w.guided[j]) cmd.attention[1] = 0.0;
}

// Asks the cache for what pair_geometry and pair_opinions read of aircraft a.
inline void prefetch_aircraft(const State& st, const StepScratch& w, std::size_t a) {
  __builtin_prefetch(&st.vx[a]), __builtin_prefetch(&st.vy[a]);
  __builtin_prefetch(&st.heading[a]), __builtin_prefetch(&w.speed[a]);
  __builtin_prefetch(&w.to_target_x[a]), __builtin_prefetch(&w.to_target_y[a]);
}

// Stage 3 for n pairs, at most PairBlock::kPairs in increasing order: kb, kb + 1, ...,
// or if `listed` those of blk.pair[0, n). Compiled for each order of the aircraft, so
// that a step in file order pays nothing for the other, and for each kind of list (the
// per-pair functions are always inlined: in four copies GCC otherwise stops inlining
// them). Returns the least distance.
template <bool Reordered, bool listed>
double pair_block(const Scenario& s, const State& st, StepScratch& w, StepOutput& out,
                  PairBlock& blk, std::size_t kb, std::size_t n) {
  const std::vector<int>& file = w.file_index;
  auto pair_k = [&](std::size_t q) { return listed ? blk.pair[q] : kb + q; };
  if constexpr (listed)
    for (std::size_t q = 0; q < n; ++q) blk.ends[q] = w.pair_update.pairs[blk.pair[q]];
  const std::span<const AircraftPair> pairs(listed ? blk.ends : w.pair_update.pairs.data() + kb, n);
  pairs_before(pairs, st.pairs, blk.before);  // whose opinions carry over
  if (s.opinion.communication)  // stage 4 then reads the other side's opinion before the step
    for (std::size_t q = 0; q < n; ++q) w.pair_before[pair_k(q)] = blk.before[q];
  for (std::size_t q = 0; q < n; ++q) {  // from the first in the file to the second
    const std::size_t i = static_cast<std::size_t>(pairs[q].first);
    const std::size_t j = static_cast<std::size_t>(pairs[q].second);
    const int flipped = Reordered && file[i] > file[j] ? 1 : 0;
    const std::size_t ends[2] = {i, j};  // selected by index, as in pair_geometry
    const std::size_t first = ends[flipped], second = ends[1 - flipped];
    if constexpr (Reordered) blk.flipped[q] = static_cast<std::uint8_t>(flipped);
    blk.dx[q] = st.x[second] - st.x[first], blk.dy[q] = st.y[second] - st.y[first];
    // What the block's later loops read of j, asked for now: i runs in order and the
    // hardware fetches it ahead, j jumps (a million aircraft: 4 ns less per aircraft-step).
    prefetch_aircraft(st, w, j);
  }
  batch_atan2(blk.dy, blk.dx, blk.bearing, n);
  bool speeds_differ = false;
  std::size_t done = 0;
#if defined(__x86_64__)
  if (cpu_runs_avx()) {  // four pairs at a time, the same bits
    const ModelParams& m = s.model;
    const avx::PairGeometryInput in{.ends = pairs.data(),
                                    .flipped = Reordered ? blk.flipped : nullptr,
                                    .pair_k = listed ? blk.pair : nullptr,
                                    .first_k = kb,
                                    .vx = st.vx.data(),
                                    .vy = st.vy.data(),
                                    .heading = st.heading.data(),
                                    .speed = w.speed.data(),
                                    .radius2 = m.radius * m.radius,
                                    .alpha = m.cbf_alpha,
                                    .eps = m.blocking_rate_eps};
    std::uint32_t redo[PairBlock::kPairs];
    std::size_t redo_count = 0;
    done = avx::pair_geometry(in, blk, out.pair.aircraft.data(), out.pair.command.data(), n,
                              speeds_differ, redo, redo_count);
    for (std::size_t r = 0; r < redo_count; ++r)  // a NaN bearing: the scalar code
      speeds_differ |= pair_geometry<Reordered>(s, st, pair_k(redo[r]), redo[r], blk, w, out.pair);
  }
#endif
  for (std::size_t q = done; q < n; ++q)
    speeds_differ |= pair_geometry<Reordered>(s, st, pair_k(q), q, blk, w, out.pair);
  batch_acos(blk.half_width_i, blk.half_width_i, n);
  if (speeds_differ) batch_acos(blk.half_width_j, blk.half_width_j, n);
  const Estimate estimate = s.opinion.estimate;
  if (s.opinion.enabled && estimate != Estimate::heading)
    batch_tanh(blk.rate_ratio_tanh, blk.rate_ratio_tanh, n);
  if (s.opinion.enabled && estimate == Estimate::blend)
    batch_cos(blk.heading_gap_cos, blk.heading_gap_cos, n);
  double closest = kInf;
  for (std::size_t q = 0; q < n; ++q) {
    const std::size_t k = pair_k(q);
    PairCommand& cmd = out.pair.command[k];
    cmd.arc[0].half_width = blk.half_width_i[q];  // j's holds i's cos if not taken
    cmd.arc[1].half_width = speeds_differ ? blk.half_width_j[q] : blk.half_width_i[q];
    pair_opinions<Reordered>(s, st, k, q, blk, w, out.pair);
    closest = std::min(closest, cmd.distance);
  }
  return closest;
}

double pair_block_in_order(const Scenario& s, const State& st, StepScratch& w, StepOutput& out,
                           PairBlock& blk, bool listed, std::size_t kb, std::size_t n) {
  if (listed)
    return w.file_index.empty() ? pair_block<false, true>(s, st, w, out, blk, kb, n)
                                : pair_block<true, true>(s, st, w, out, blk, kb, n);
  return w.file_index.empty() ? pair_block<false, false>(s, st, w, out, blk, kb, n)
                              : pair_block<true, false>(s, st, w, out, blk, kb, n);
}

// Stage 3 for the pairs of [kb, ke) whose j is at least e (those that link the chunk
// ending at e to a later one), gathered into blocks. Returns the least distance.
double linking_pairs(const Scenario& s, const State& st, StepScratch& w, StepOutput& out,
                     PairBlock& blk, std::size_t kb, std::size_t ke, std::size_t e) {
  const std::vector<AircraftPair>& pairs = w.pair_update.pairs;
  double closest = kInf;
  std::size_t n = 0;
  for (std::size_t k = kb; k < ke; ++k) {
    blk.pair[n] = k;
    n += static_cast<std::size_t>(pairs[k].second) >= e ? 1 : 0;  // kept only if it links
    if (n == PairBlock::kPairs || (k + 1 == ke && n > 0)) {
      closest = std::min(closest, pair_block_in_order(s, st, w, out, blk, true, 0, n));
      n = 0;
    }
  }
  return closest;
}

// Stage 3 for the pairs of [kb, ke) whose j is below e (within the chunk), in runs of
// consecutive pairs cut into blocks; one run in the last chunk (e = the aircraft count),
// which no pair leaves. Returns the least distance.
double chunk_pairs(const Scenario& s, const State& st, StepScratch& w, StepOutput& out,
                   PairBlock& blk, std::size_t kb, std::size_t ke, std::size_t e,
                   std::size_t aircraft) {
  const std::vector<AircraftPair>& pairs = w.pair_update.pairs;
  double closest = kInf;
  for (std::size_t k = kb; k < ke;) {
    const std::size_t run = k;
    if (e == aircraft) k = ke;
    while (k < ke && static_cast<std::size_t>(pairs[k].second) < e) ++k;
    for_blocks(run, k, PairBlock::kPairs, [&](std::size_t sb, std::size_t se) {
      closest = std::min(closest, pair_block_in_order(s, st, w, out, blk, false, sb, se - sb));
    });
    while (k < ke && static_cast<std::size_t>(pairs[k].second) >= e) ++k;  // done by linking_pairs
  }
  return closest;
}

// ---------------------------------------------------------------------------------
// Stage 4, per aircraft: the nominal heading (opinion-guided, E10), the safe heading
// (the filter over the union of its unsafe arcs) and the mode (Def. 1).

// Stage 4's arrays as plain addresses, taken once per chunk (as fly_block's FlyArrays):
// the byte stores of the mode and the infeasible flag may alias anything, so through the
// vectors the compiler would load each array's address again after every one of them.
struct DecideArrays {
  const int* pair_offsets;     // the per-aircraft index (CSR), entries 2 k + side
  int* pair_index;             // rows re-sorted by file index in another aircraft order
  const int* file_index;       // nullptr: the aircraft are stepped in file order
  PairState* pairs_next;       // (i, j) and the opinions before the step (stage 3)
  const PairState* pairs;      // the state before the step (st.pairs)
  const int* pair_before;      // where pair k stood in it, or -1
  const PairCommand* command;  // stage 3's per-pair results
  const double* margin_i;      // network coupling: E5 on each side's desired heading
  const double* margin_j;
  const double* opinion;       // network coupling: z_i before the step, else nullptr
  double* opinion_next;        // network coupling: z_i after it, else nullptr
  const std::uint8_t* arrived;
  const std::uint8_t* guided;
  const double* bias;
  const double* speed;    // m/s, each aircraft's
  const double* desired;  // Commands' arrays, desired written by stage 2
  double* nominal;
  double* safe;
  double* opinion_out;
  double* attention;
  Mode* mode;
  std::uint8_t* infeasible;
};

DecideArrays decide_arrays(const State& st, StepScratch& w, StepOutput& out) {
  Commands& c = out.commands;
  return {.pair_offsets = w.pair_offsets.data(),
          .pair_index = w.pair_index.data(),
          .file_index = w.file_index.empty() ? nullptr : w.file_index.data(),
          .pairs_next = w.pairs_next.data(),
          .pairs = st.pairs.data(),
          .pair_before = w.pair_before.data(),
          .command = out.pair.command.data(),
          .margin_i = w.margin_i.data(),
          .margin_j = w.margin_j.data(),
          .opinion = st.opinion.empty() ? nullptr : st.opinion.data(),
          .opinion_next = st.opinion.empty() ? nullptr : w.opinion_next.data(),
          .arrived = st.arrived.data(),
          .guided = w.guided.data(),
          .bias = w.bias.data(),
          .speed = w.speed.data(),
          .desired = c.desired.data(),
          .nominal = c.nominal.data(),
          .safe = c.safe.data(),
          .opinion_out = c.opinion.data(),
          .attention = c.attention.data(),
          .mode = c.mode.data(),
          .infeasible = c.infeasible.data()};
}

// Network coupling: aircraft i's one opinion z_i (E8 with the other's opinion the mean
// estimate over its neighbours, or their mean opinion with opinion.communication; the
// largest attention of its pairs) and the bearing of
// its most urgent threat, the least E5 margin on its desired heading (E10 steers from
// it). With one neighbour this is the pair's E8 bit for bit (the sum of one estimate
// is that estimate). Writes d.opinion_next[i]; returns z_i before the step, the bearing
// that steers E10 and the attention.
struct NetworkOpinion {
  double z = 0.0, bearing = 0.0, attention = 0.0;
};
NetworkOpinion network_opinion(const OpinionParams& op, double dt, const DecideArrays& d,
                               std::size_t i, std::size_t threats) {
  const int begin = d.pair_offsets[i], end = d.pair_offsets[i + 1];
  NetworkOpinion n;
  n.z = d.opinion[i];
  double sum = 0.0, least_margin = kInf;
  for (int q = begin; q < end; ++q) {
    const std::size_t k = index_pair(d.pair_index[q]);
    const PairState& ps = d.pairs_next[k];  // (i, j) from stage 3
    const bool first = index_side(d.pair_index[q]) == 0;
    const double zhat = op.communication ? d.opinion[static_cast<std::size_t>(first ? ps.j : ps.i)]
                        : ps.zhat[first ? 0 : 1];
    const double margin = first ? d.margin_i[k] : d.margin_j[k];
    sum = q == begin ? zhat : sum + zhat;
    const PairCommand& cmd = d.command[k];
    n.attention = std::max(n.attention, cmd.attention[first ? 0 : 1]);
    if (margin < least_margin || q == begin)
      least_margin = margin, n.bearing = cmd.arc[first ? 0 : 1].bearing;
  }
  const double other = sum / static_cast<double>(end - begin);
  const double a = self_weight_for(op, threats);
  d.opinion_next[i] = n.z + dt * opinion_rate(op, a, n.z, other, n.attention, d.bias[i]);
  return n;
}

// The opinion of pair k's other side before the step (0 for a pair new this step).
double other_opinion_before(const DecideArrays& d, std::size_t k, int side) {
  const int before = d.pair_before[k];
  return before >= 0 ? d.pairs[static_cast<std::size_t>(before)].z[1 - side] : 0.0;
}

// Aircraft a's row of pairs in the order of its partners' file indices, the order a
// step in file order lists them in (its pairs are sorted by file index), when the
// aircraft are stepped in another order. Rows stay sorted until the index is rebuilt,
// so insertion sort mostly compares; decide_aircraft reads these pairs next anyway.
void sort_row_by_file_index(const DecideArrays& d, std::size_t a) {
  int* const row = d.pair_index + d.pair_offsets[a];
  const int length = d.pair_offsets[a + 1] - d.pair_offsets[a];
  auto partner = [&](int entry) {
    const PairState& ps = d.pairs_next[index_pair(entry)];  // (i, j) as in st.pairs
    return d.file_index[static_cast<std::size_t>(index_side(entry) == 0 ? ps.j : ps.i)];
  };
  for (int q = 1; q < length; ++q)
    for (int r = q; r > 0 && partner(row[r]) < partner(row[r - 1]); --r)
      std::swap(row[r], row[r - 1]);
}

// What decide_aircraft reads of the scenario, copied into the chunk's frame (which no
// store through the arrays can reach).
struct DecideParams {
  OpinionParams opinion;
  double dt = 0.0;                 // s
  double blocking_rate_eps = 0.0;  // rad/s, Def. 1's still line of sight
  Lookahead ahead;                 // the least-violating heading's constants
};

// With pair coupling and several pairs, the pair with the strongest opinion
// |tanh(kz z)| (the largest |z|, the first pair on a tie) steers the nominal heading;
// with network coupling the aircraft's own opinion does, from its most urgent threat.
void decide_aircraft(const DecideParams& p, const DecideArrays& d, std::size_t i,
                     std::vector<UnsafeArc>& arcs) {
  const OpinionParams& op = p.opinion;
  if (d.opinion_next != nullptr) d.opinion_next[i] = 0.0;  // network coupling: no neighbours, no opinion
  if (d.arrived[i]) {  // arrived aircraft are in no pair: no opinion of theirs to step
    d.nominal[i] = d.safe[i] = d.desired[i];
    d.opinion_out[i] = d.attention[i] = 0.0;
    d.mode[i] = Mode::arrived, d.infeasible[i] = 0;
    return;
  }
  const double desired = d.desired[i];
  const int begin = d.pair_offsets[i], end = d.pair_offsets[i + 1];
  if (begin == end) {  // alone (most of a sparse crowd): the desired heading is safe
    d.nominal[i] = d.safe[i] = desired;
    d.opinion_out[i] = d.attention[i] = 0.0;
    d.mode[i] = Mode::cruising, d.infeasible[i] = 0;
    return;
  }
  if (d.file_index != nullptr && end - begin > 1) sort_row_by_file_index(d, i);
  double opinion = 0.0, strength = -1.0, att = 0.0;
  double steering_bearing = 0.0;  // rad, to the other aircraft of the strongest-opinion pair
  bool desired_unsafe = false, blocking = false;
  const std::size_t count = static_cast<std::size_t>(end - begin);
  if (arcs.size() < count) arcs.resize(count);  // grows to the most arcs an aircraft had
  UnsafeArc* const arc_list = arcs.data();
  const bool guided = op.enabled && d.guided[i] != 0;
  const bool network = guided && op.coupling == Coupling::network;
  // Pair coupling: E8 for aircraft i's side of each pair, its a from self_weight_for with
  // the count of unsafe arcs, counted first so that one pass over the pairs does the rest.
  // Each side of a pair is written by its own aircraft only, so chunks of aircraft on
  // different threads never write the same element.
  const bool per_pair = op.enabled && op.coupling == Coupling::pair;
  std::size_t threats = 0;
  static_assert(kCrowdThreats >= 2, "one pair side alone never makes a crowd's a");
  if (per_pair && count > 1)
    for (int q = begin; q < end; ++q)
      threats += d.command[index_pair(d.pair_index[q])].arc[index_side(d.pair_index[q])].half_width > 0.0;
  const double a = self_weight_for(op, threats), bias = d.bias[i];
  // Which side of pair k aircraft i is picks its arc and attention by index, and the
  // loop selects instead of branching: both sides and both outcomes are coin tosses.
  std::size_t unsafe = 0;  // arc_list[0, unsafe): the non-empty arcs, in pair order
  for (int q = begin; q < end; ++q) {
    const std::size_t k = index_pair(d.pair_index[q]);
    const int side = index_side(d.pair_index[q]);  // from the entry: no wait for the pair's i
    const PairCommand& cmd = d.command[k];
    const UnsafeArc arc = cmd.arc[side];
    arc_list[unsafe] = arc;  // kept only when not empty: an empty arc constrains nothing
    unsafe += arc.half_width > 0.0 ? 1 : 0;
    PairState& next = d.pairs_next[k];
    const double z = next.z[side];  // before the step (pair_opinions copied it)
    if (guided && !network) {
      // |tanh(kz z)| grows with |z|: compare |z| and take tanh once, for the winner.
      const bool stronger = std::abs(z) > strength;
      strength = stronger ? std::abs(z) : strength;
      opinion = stronger ? z : opinion;
      steering_bearing = stronger ? arc.bearing : steering_bearing;
      att = std::max(att, cmd.attention[side]);
    }
    if (per_pair) {  // E8 (opinions are on, so guided is the aircraft's own flag)
      // The other side's opinion (communication) from the state before the step (0 for a
      // new pair): its aircraft may have stepped it in pairs_next already.
      const double other = !op.communication ? next.zhat[side] : other_opinion_before(d, k, side);
      next.z[side] =
          guided ? z + p.dt * opinion_rate(op, a, z, other, cmd.attention[side], bias) : 0.0;
    }
    if (inside(arc, desired)) {
      desired_unsafe = true;
      if (std::abs(cmd.bearing_rate) < p.blocking_rate_eps) blocking = true;
    }
  }
  if (network && count > 0) {
    const NetworkOpinion n = network_opinion(op, p.dt, d, i, unsafe);
    opinion = n.z, strength = std::abs(n.z), att = n.attention, steering_bearing = n.bearing;
  }
  // The mode above is judged on the desired heading; the guidance steers from the goal.
  const double goal = guided ? crowd_goal(desired, unsafe, op.crowd_detour) : desired;
  double nominal = goal;
  if (strength >= 0.0) {
    const double t = opinion == 0.0 ? opinion : batch_tanh_one(op.kz * opinion);  // tanh(+-0) = +-0
    nominal = guided_heading(goal, steering_bearing, t);
  }
  // filter_many spelled out: the speed is loaded only where two or more arcs may need it.
  const std::span<const UnsafeArc> unsafe_arcs(arc_list, unsafe);
  const FilterResult f = unsafe > 1 ? filter_union(unsafe_arcs, nominal, p.ahead, d.speed[i])
                                    : filter_few(unsafe_arcs, nominal);
  d.nominal[i] = nominal, d.opinion_out[i] = opinion, d.attention[i] = att;
  d.safe[i] = f.heading, d.infeasible[i] = f.feasible ? 0 : 1;
  d.mode[i] = !desired_unsafe ? Mode::cruising : blocking ? Mode::blocking : Mode::avoiding;
}

// ---------------------------------------------------------------------------------
// Stage 5, per aircraft: track the safe heading, add noise, fly and arrive.

// Aircraft [b, e) of one chunk, at most FlightBlock::kAircraft.
void integrate_block(const Flight& f, State& st, const StepScratch& w, const Commands& c,
                     FlightBlock& blk, std::size_t b, std::size_t e) {
  const std::size_t n = e - b;
  if (f.noise_std > 0.0)  // arrived aircraft draw too, unused: the lanes do not branch
    batch_standard_normal(w.noise_key.data() + b, static_cast<std::uint64_t>(st.step), blk.noise, n);
  turn_block(f, c.safe.data() + b, blk.noise, st.arrived.data() + b, st.heading.data() + b, n);
  batch_sincos(st.heading.data() + b, blk.sin_heading, blk.cos_heading, n);
  const FlyArrays a{.sin_heading = blk.sin_heading,
                    .cos_heading = blk.cos_heading,
                    .speed = w.speed.data() + b,
                    .target_x = w.target_x.data() + b,
                    .target_y = w.target_y.data() + b,
                    .x = st.x.data() + b,
                    .y = st.y.data() + b,
                    .vx = st.vx.data() + b,
                    .vy = st.vy.data() + b,
                    .arrived = st.arrived.data() + b,
                    .arrival_time = st.arrival_time.data() + b};
  fly_block(f, a, static_cast<double>(st.step + 1) * f.dt, n);
}

// ---------------------------------------------------------------------------------
// Aircraft per block of stages 3-5: the block's pairs and aircraft stay in the L2 cache
// (sparse: about 512 pairs, 200 KB), and its pairs fill whole blocks of PairBlock.
constexpr std::size_t kFusedBlock = 1024;

// Stages 3-5 together, aircraft block by aircraft block: a block's pairs (stage 3), then
// its aircraft decide (4) and fly (5). What stage 3 wrote of a block's pairs is then
// still in the cache when stage 4 reads it, and so are stage 4's headings and the
// aircraft's state when stage 5 flies them (a million aircraft: otherwise read back from
// memory). It computes what the stages one after the other would, because a pair is
// listed under its i, the smaller index: when a block decides, every pair of its
// aircraft is done (under this block or an earlier one), and a later block's pairs read
// no aircraft of a block that has flown. On several threads a pair that links two
// chunks would break that (one chunk's aircraft could fly before the other reads them,
// or decide before their pair is done), so those pairs go first, before any chunk
// flies. Arrays per chunk: see StepScratch.
void pairs_decide_fly(const Scenario& s, State& st, StepScratch& w, StepOutput& out) {
  const std::size_t n = st.x.size();
  ThreadPool* const pool = w.pool.get();
  const std::vector<AircraftPair>& pairs = w.pair_update.pairs;
  // Each chunk at least kAircraftGrain units of work, an aircraft and each side of a
  // pair one unit each: a dense crowd (ring-1000: 2.7 pairs per aircraft) splits sooner.
  const std::size_t units = n + 2 * pairs.size();
  const std::size_t grain =
      units == 0 ? kAircraftGrain : std::max<std::size_t>(1, kAircraftGrain * n / units);
  const std::size_t chunks = static_cast<std::size_t>(chunk_count(pool, n, grain));
  w.chunk_min.assign(chunks, kInf), w.chunk_infeasible.assign(chunks, 0);
  if (w.pair_blocks.size() < chunks) w.pair_blocks.resize(chunks);
  if (w.flight_blocks.size() < chunks) w.flight_blocks.resize(chunks);
  if (w.chunk_arcs.size() < chunks) w.chunk_arcs.resize(chunks);
  auto first_pair_of = [&](std::size_t from, std::size_t a) {  // the first from `from` whose i >= a
    const auto at = std::partition_point(
        pairs.begin() + static_cast<long>(from), pairs.end(),
        [&](const AircraftPair& p) { return static_cast<std::size_t>(p.first) < a; });
    return static_cast<std::size_t>(at - pairs.begin());
  };
  const Flight f = flight(s);
  if (chunks > 1)  // the pairs that link two chunks (none leaves the last)
    for_chunks(pool, n, grain, [&](int c, std::size_t b, std::size_t e) {
      const std::size_t cc = static_cast<std::size_t>(c);
      if (e < n)
        w.chunk_min[cc] = linking_pairs(s, st, w, out, w.pair_blocks[cc], first_pair_of(0, b),
                                        first_pair_of(0, e), e);
    });
  for_chunks(pool, n, grain, [&](int c, std::size_t b, std::size_t e) {
    const std::size_t cc = static_cast<std::size_t>(c);
    double closest = w.chunk_min[cc];
    int infeasible = 0;
    const DecideArrays d = decide_arrays(st, w, out);  // stage 3 resizes nothing
    const DecideParams params{.opinion = s.opinion,
                              .dt = s.sim.dt,
                              .blocking_rate_eps = s.model.blocking_rate_eps,
                              .ahead = {.alpha = s.model.cbf_alpha,
                                        .radius = s.model.radius,
                                        .horizon = s.sim.dt}};
    std::vector<UnsafeArc>& arcs = w.chunk_arcs[cc].arcs;
    std::size_t kb = first_pair_of(0, b);
    for_blocks(b, e, kFusedBlock, [&](std::size_t sb, std::size_t se) {
      const std::size_t ke = first_pair_of(kb, se);  // the block's pairs: [kb, ke)
      closest = std::min(closest, chunk_pairs(s, st, w, out, w.pair_blocks[cc], kb, ke, e, n));
      kb = ke;
      for (std::size_t i = sb; i < se; ++i) {
        decide_aircraft(params, d, i, arcs);
        infeasible += d.infeasible[i];
      }
      for_blocks(sb, se, FlightBlock::kAircraft, [&](std::size_t fb, std::size_t fe) {
        integrate_block(f, st, w, out.commands, w.flight_blocks[cc], fb, fe);
      });
    });
    w.chunk_min[cc] = closest, w.chunk_infeasible[cc] = infeasible;
  });
  out.min_distance = kInf, out.infeasible_count = 0;
  for (std::size_t c = 0; c < chunks; ++c)
    out.min_distance = std::min(out.min_distance, w.chunk_min[c]),
    out.infeasible_count += w.chunk_infeasible[c];
}

// ---------------------------------------------------------------------------------
// Stage 6: the next state that stages 3-4 wrote becomes the state.

// Swapped, not copied: stages 3-4 wrote every field of every pair's next state (and,
// with network coupling, every aircraft's next opinion).
void update_opinions(State& st, StepScratch& w) {
  if (!st.opinion.empty()) st.opinion.swap(w.opinion_next);
  st.pairs.swap(w.pairs_next);
}

}  // namespace

void fix_aircraft(const Scenario& s, StepWork& work) {
  StepScratch& w = *work.scratch;
  const std::size_t n = s.aircraft.size();
  for (auto* v : {&w.target_x, &w.target_y, &w.speed, &w.bias}) v->resize(n);
  w.guided.resize(n);
  copy_aircraft(s, w, 0, n);
  w.aircraft_fixed = true;
}

// The stages in order (Box2D's b2World_Step, MuJoCo's mj_step); stages 2-4 decide
// from the state before the step only, 5 and 6 write the new state (RVO2's doStep).
void step(const Scenario& s, State& st, StepWork& work) {
  StepScratch& w = *work.scratch;
  StepOutput& out = work.output;
  out.rebuilt = pair_up(s, st, w);  // 1. this step's pairs, and their index
  size_opinions(s, st);
  size_arrays(s, st, w, out);
  desired_headings(s, st, w, out);  // 2. per aircraft: theta*
  pairs_decide_fly(s, st, w, out);  // 3-5, block by block: per pair: geometry, arcs, attention,
                                    //   next estimates; per aircraft: opinions, nominal and safe
                                    //   heading, mode (4); turn, fly, arrive (5)
  update_opinions(st, w);           // 6. the pairs' next state (and opinions) swapped in
  ++st.step;
  st.time = static_cast<double>(st.step) * s.sim.dt;
}

}  // namespace sidestep
