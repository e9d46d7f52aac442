#include "live_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/param_table.h"
#include "core/run.h"
#include "core/scenario_io.h"
#include "live_recording.h"

namespace sidestep::editor {

namespace {

// Keep the history within about this many aircraft-frames (~70 bytes each, both runs).
constexpr double kMaxEntries = 2.0e6;

// Whether a live run of a can go on as one of b: the same aircraft and every value
// that fixes the run from t = 0 (the rows marked restarts() in core/params.h) equal.
bool same_geometry(const Scenario& a, const Scenario& b) {
  if (a.aircraft.size() != b.aircraft.size()) return false;
  for (const Param& p : all_params()) {
    if (!p.rule.is_restarting) continue;
    const std::size_t n = p.section == Section::aircraft ? a.aircraft.size() : 1;
    for (std::size_t i = 0; i < n; ++i)
      if (!same_value(p, a, b, i)) return false;
  }
  return true;
}

// The newest frame: the current states, commands not decided yet.
void append_provisional(LiveRun& r) {
  RunHistory& h = r.history;
  const std::size_t n = h.aircraft();
  append_live_frame(h.live, r.state, nullptr);
  if (r.ghost_on) append_live_frame(h.ghost, r.ghost, nullptr);
  for (std::size_t i = 0; i < n; ++i)
    h.attention.push_back(h.step.empty() ? 0.0f : h.attention[h.attention.size() - n]);
  h.step.push_back(r.state.step);
}

// Keep the first `frames` frames (and the keyframes among them).
void keep(LiveRun& r, std::size_t frames) {
  RunHistory& h = r.history;
  keep_frames(h.live, frames);
  keep_frames(h.ghost, frames);
  h.attention.resize(std::min(h.attention.size(), frames * h.aircraft()));
  h.step.resize(std::min(h.step.size(), frames));
  while (!r.keyframes.empty() && r.keyframes.back().sample >= frames) r.keyframes.pop_back();
}

void raw_step(LiveRun& r) {
  apply_moves(r.moves, r.state);
  step(r.scenario, r.state, r.work);
  if (r.ghost_on) {
    apply_moves(r.moves, r.ghost);
    step(r.ghost_scenario, r.ghost, r.ghost_work);
  }
}

void apply_due_moves(LiveRun& r) {
  apply_moves(r.moves, r.state);
  if (r.ghost_on) apply_moves(r.moves, r.ghost);
}

// Makes frame `target` the newest: the state is re-stepped from the keyframe before it
// (exact: the simulation is deterministic), the moves due there are applied and the
// history after it is dropped. `restep` false: the newest frame's state is current.
void cut_to(LiveRun& r, std::size_t target, bool restep) {
  RunHistory& h = r.history;
  if (target >= h.samples()) return;
  if (restep || target + 1 < h.samples()) {
    const Keyframe* key = nullptr;
    for (const Keyframe& k : r.keyframes)
      if (k.sample <= target) key = &k;
    r.state = key ? key->live : initial_state(r.scenario);
    r.ghost = key ? key->ghost : r.ghost_on ? initial_state(r.ghost_scenario) : State{};
    while (r.state.step < h.step[target]) raw_step(r);
  }
  keep(r, target);
  apply_due_moves(r);
  append_provisional(r);
}

// Make the state the one of the frame shown, so that stepping continues from there.
void resume_from_view(LiveRun& r) {
  if (r.view < 0) return;
  const std::size_t target = static_cast<std::size_t>(r.view);
  r.view = -1;
  if (target + 1 < r.history.samples()) cut_to(r, target, false);
}

// The last sample at or before `step`.
std::size_t sample_at_step(const RunHistory& h, std::int64_t step) {
  const auto after = std::upper_bound(h.step.begin(), h.step.end(), step);
  return after == h.step.begin() ? 0 : static_cast<std::size_t>(after - h.step.begin()) - 1;
}

// The moves changed from `step` on: keyframes from there may hold the old ones.
void redo_from_step(LiveRun& r, std::int64_t step) {
  if (step > r.state.step) return;  // not reached yet: applied when it is
  const std::size_t k = sample_at_step(r.history, step);
  while (!r.keyframes.empty() && r.history.step[r.keyframes.back().sample] >= step) r.keyframes.pop_back();
  r.view = -1;
  cut_to(r, k, true);
}

}  // namespace

bool finished(const LiveRun& r) {
  return !r.problem.empty() || all_arrived(r.state) || r.state.step >= max_steps(r.scenario);
}

std::size_t shown_sample(const LiveRun& r) {
  const std::size_t n = r.history.samples();
  if (n == 0) return 0;
  return r.view < 0 ? n - 1 : std::min<std::size_t>(static_cast<std::size_t>(r.view), n - 1);
}

double shown_time(const LiveRun& r) {
  return r.history.samples() ? r.history.live.time[shown_sample(r)] : 0.0;
}

double recorded_time(const LiveRun& r) { return r.history.live.end_time(); }

void restart(LiveRun& r) {
  r.problem = validate_scenario(r.scenario);
  r.history = RunHistory{};
  r.keyframes.clear();
  r.view = -1;
  r.debt = 0.0;
  r.work = StepWork{};
  r.ghost_work = StepWork{};
  r.ghost_scenario = r.scenario;
  r.ghost_scenario.opinion.enabled = false;
  const std::size_t n = r.scenario.aircraft.size();
  if (!r.problem.empty()) {
    r.state = State{};
    r.ghost = State{};
    r.playing = false;
    r.history.live = preview_recording(r.scenario);
    r.history.ghost.aircraft = n;
    return;
  }
  r.state = initial_state(r.scenario);
  r.ghost = r.ghost_on ? initial_state(r.ghost_scenario) : State{};
  const double steps = static_cast<double>(std::max<std::int64_t>(1, max_steps(r.scenario)));
  r.history.live.aircraft = r.history.ghost.aircraft = n;
  r.history.steps_per_sample =
      static_cast<int>(std::max(1.0, std::ceil(static_cast<double>(n) * steps / kMaxEntries)));
  r.samples_per_keyframe = static_cast<std::size_t>(
      std::max(1.0, std::round(1.0 / (r.scenario.sim.dt * r.history.steps_per_sample))));
  apply_due_moves(r);
  append_provisional(r);
}

void sync_scenario(LiveRun& r, const Scenario& s, const std::vector<Perturbation>& moves) {
  const bool can_continue = r.problem.empty() && r.history.samples() > 0 &&
                            same_geometry(r.scenario, s) && validate_scenario(s).empty();
  const std::int64_t changed = first_difference(r.moves, moves);
  r.scenario = s;
  r.moves = moves;
  if (!can_continue) {
    restart(r);
    return;
  }
  r.ghost_scenario = s;
  r.ghost_scenario.opinion.enabled = false;
  const bool view_before_change =
      r.view >= 0 && r.history.step[static_cast<std::size_t>(r.view)] < changed;
  if (changed >= 0 && !view_before_change) redo_from_step(r, changed);
  resume_from_view(r);
}

void step_once(LiveRun& r) {
  RunHistory& h = r.history;
  if (r.view >= 0) {  // replaying: the next recorded frame
    r.view = static_cast<std::size_t>(r.view) + 2 >= h.samples() ? -1 : r.view + 1;
    return;
  }
  if (finished(r)) return;
  const std::size_t frame = h.samples() - 1;  // the provisional frame, decided now
  keep(r, frame);
  if (frame % r.samples_per_keyframe == 0) r.keyframes.push_back({frame, r.state, r.ghost});
  apply_due_moves(r);
  const State live_before = r.state, ghost_before = r.ghost;
  raw_step(r);
  append_live_frame(h.live, live_before, &r.work.output);
  if (r.ghost_on) append_live_frame(h.ghost, ghost_before, &r.ghost_work.output);
  for (double u : r.work.output.commands.attention) h.attention.push_back(static_cast<float>(u));
  h.step.push_back(live_before.step);
  for (int k = 1; k < h.steps_per_sample && !finished(r); ++k) raw_step(r);
  append_provisional(r);
}

void set_playing(LiveRun& r, bool playing) {
  if (playing && !r.problem.empty()) return;
  // At the end of a finished run, play replays the recording from t = 0 (it is kept).
  if (playing && r.view < 0 && finished(r) && r.history.samples() > 1) r.view = 0;
  r.playing = playing;
  r.debt = 0.0;
}

void advance(LiveRun& r, double wall_dt, double budget_s) {
  r.lagging = false;
  if (!r.playing) return;
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const double sample_dt = r.scenario.sim.dt * r.history.steps_per_sample;
  r.debt += r.speed * std::min(wall_dt, 0.1);
  while (r.view >= 0 && r.debt >= sample_dt) {  // replaying the recording
    step_once(r);
    r.debt -= sample_dt;
  }
  if (r.view >= 0) return;
  while (r.debt >= sample_dt && !finished(r)) {
    step_once(r);
    r.debt -= sample_dt;
    if (std::chrono::duration<double>(clock::now() - start).count() > budget_s) {
      r.lagging = r.debt >= sample_dt;
      r.debt = 0.0;
      break;
    }
  }
  if (finished(r)) r.playing = false;
}

RecordedSpell longest_recorded_spell(const RunHistory& h) {
  RecordedSpell best;
  const Recording& rec = h.live;
  for (std::size_t i = 0; i < rec.aircraft; ++i) {
    std::size_t run = 0;
    for (std::size_t f = 0; f < rec.frames(); ++f) {
      run = rec.mode[rec.at(f, i)] == Mode::blocking ? run + 1 : 0;
      const std::size_t first = f + 1 - run;
      if (run > best.samples || (run > 0 && run == best.samples && first < best.first))
        best = {static_cast<int>(i), first, run};
    }
  }
  return best;
}

void scrub_to(LiveRun& r, std::size_t sample) {
  if (r.history.samples() == 0) return;
  r.playing = false;
  r.view = sample + 1 >= r.history.samples() ? -1 : static_cast<long long>(sample);
}

}  // namespace sidestep::editor
