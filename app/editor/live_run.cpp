#include "live_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/run.h"
#include "core/scenario_io.h"

namespace sidestep::editor {

namespace {

// Keep the history within about this many aircraft-samples (~35 bytes each).
constexpr double kMaxEntries = 2.0e6;

bool same_geometry(const Scenario& a, const Scenario& b) {
  if (a.aircraft.size() != b.aircraft.size() || a.sim.dt != b.sim.dt || a.sim.seed != b.sim.seed)
    return false;
  for (std::size_t i = 0; i < a.aircraft.size(); ++i) {
    if (a.aircraft[i].start != b.aircraft[i].start ||
        a.aircraft[i].heading != b.aircraft[i].heading)
      return false;
  }
  return true;
}

void record(LiveRun& r, bool with_commands) {
  RunHistory& h = r.history;
  const std::size_t n = r.state.x.size();
  h.time.push_back(r.state.time);
  h.step.push_back(r.state.step);
  for (std::size_t i = 0; i < n; ++i) {
    h.x.push_back(static_cast<float>(r.state.x[i]));
    h.y.push_back(static_cast<float>(r.state.y[i]));
    h.heading.push_back(static_cast<float>(r.state.heading[i]));
    const Commands& c = r.work.commands;
    const bool known = with_commands && c.mode.size() == n;
    h.opinion.push_back(known ? static_cast<float>(c.opinion[i]) : 0.0f);
    h.attention.push_back(known ? static_cast<float>(c.attention[i]) : 0.0f);
    h.mode.push_back(known ? c.mode[i] : (r.state.arrived[i] ? Mode::arrived : Mode::cruising));
    const Commands& g = r.ghost_work.commands;
    h.ghost_x.push_back(static_cast<float>(r.ghost.x[i]));
    h.ghost_y.push_back(static_cast<float>(r.ghost.y[i]));
    h.ghost_heading.push_back(static_cast<float>(r.ghost.heading[i]));
    h.ghost_mode.push_back(with_commands && g.mode.size() == n ? g.mode[i] : Mode::cruising);
  }
  if ((h.samples() - 1) % r.samples_per_keyframe == 0)
    r.keyframes.push_back({h.samples() - 1, r.state, r.ghost});
}

template <class T>
void keep_first(std::vector<T>& v, std::size_t count) {
  if (v.size() > count) v.resize(count);
}

// Drop the samples after `last`, keeping the arrays consistent.
void truncate_after(LiveRun& r, std::size_t last) {
  RunHistory& h = r.history;
  const std::size_t samples = last + 1, n = static_cast<std::size_t>(h.aircraft);
  keep_first(h.time, samples);
  keep_first(h.step, samples);
  for (auto* v : {&h.x, &h.y, &h.heading, &h.opinion, &h.attention, &h.ghost_x, &h.ghost_y,
                  &h.ghost_heading})
    keep_first(*v, samples * n);
  keep_first(h.mode, samples * n);
  keep_first(h.ghost_mode, samples * n);
  while (!r.keyframes.empty() && r.keyframes.back().sample > last) r.keyframes.pop_back();
}

void raw_step(LiveRun& r) {
  step(r.scenario, r.state, r.work);
  step(r.ghost_scenario, r.ghost, r.ghost_work);
}

// Make the state the one of the sample shown, so that stepping continues from there.
void resume_from_view(LiveRun& r) {
  if (r.view < 0) return;
  const std::size_t target = static_cast<std::size_t>(r.view);
  r.view = -1;
  if (target + 1 >= r.history.samples()) return;
  const Keyframe* key = nullptr;
  for (const Keyframe& k : r.keyframes)
    if (k.sample <= target) key = &k;
  r.state = key->live;
  r.ghost = key->ghost;
  while (r.state.step < r.history.step[target]) raw_step(r);
  truncate_after(r, target);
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
  if (!r.problem.empty()) {
    r.state = State{};
    r.ghost = State{};
    r.playing = false;
    return;
  }
  r.state = initial_state(r.scenario);
  r.ghost = initial_state(r.ghost_scenario);
  const double n = static_cast<double>(r.scenario.aircraft.size());
  const double steps = static_cast<double>(std::max<std::int64_t>(1, max_steps(r.scenario)));
  r.history.aircraft = static_cast<int>(r.scenario.aircraft.size());
  r.history.steps_per_sample = static_cast<int>(std::max(1.0, std::ceil(n * steps / kMaxEntries)));
  r.samples_per_keyframe =
      static_cast<std::size_t>(std::max(1.0, std::round(1.0 / (r.scenario.sim.dt *
                                                               r.history.steps_per_sample))));
  record(r, false);
}

void sync_scenario(LiveRun& r, const Scenario& s) {
  const bool can_continue = r.problem.empty() && !r.history.time.empty() &&
                            same_geometry(r.scenario, s) && validate_scenario(s).empty();
  r.scenario = s;
  if (!can_continue) {
    restart(r);
    return;
  }
  r.ghost_scenario = s;
  r.ghost_scenario.opinion.enabled = false;
  resume_from_view(r);
}

void step_once(LiveRun& r) {
  resume_from_view(r);
  if (finished(r)) return;
  for (int k = 0; k < r.history.steps_per_sample && !finished(r); ++k) raw_step(r);
  record(r, true);
}

void set_playing(LiveRun& r, bool playing) {
  if (playing && !r.problem.empty()) return;
  if (playing && r.view >= 0) resume_from_view(r);
  if (playing && finished(r)) restart(r);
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

void scrub_to(LiveRun& r, std::size_t sample) {
  if (r.history.samples() == 0) return;
  r.playing = false;
  r.view = sample + 1 >= r.history.samples() ? -1 : static_cast<long long>(sample);
}

}  // namespace sidestep::editor
