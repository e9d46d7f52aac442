#include "recording.h"

#include <algorithm>
#include <array>

#include "run.h"

namespace sidestep {

std::size_t Recording::frame_at(double t) const {
  if (time.empty()) return 0;
  const auto it = std::upper_bound(time.begin(), time.end(), t + 1e-9);
  return it == time.begin() ? 0 : static_cast<std::size_t>(it - time.begin()) - 1;
}

Recorder::Recorder(const Scenario& s, double interval)
    : interval_(interval > 0.0 ? interval : 0.0) {
  rec_.aircraft = s.aircraft.size();
  rec_.pair_begin.push_back(0);
}

void Recorder::observe(const State& before, const StepOutput& step) {
  if (!due(before)) return;
  append_frame(rec_, before, &step);
  // Keep the sample times on the grid k * interval even when dt does not divide it.
  while (next_time_ <= before.time + 1e-9) next_time_ += interval_ > 0.0 ? interval_ : 1e-300;
}

void Recorder::finish(const State& final_state) {
  if (finished_) return;
  append_frame(rec_, final_state, nullptr);
  finished_ = true;
}

void append_frame(Recording& r, const State& st, const StepOutput* step, PairsKept kept) {
  if (r.pair_begin.empty()) r.pair_begin.push_back(0);
  const std::size_t n = r.aircraft;
  const std::size_t prev = r.frames() == 0 ? 0 : r.at(r.frames() - 1, 0);
  const bool have_prev = r.frames() > 0;
  r.time.push_back(st.time);
  for (std::size_t i = 0; i < n; ++i) {
    r.x.push_back(static_cast<float>(st.x[i]));
    r.y.push_back(static_cast<float>(st.y[i]));
    r.heading.push_back(static_cast<float>(st.heading[i]));
    if (step) {
      const Commands& c = step->commands;
      r.desired.push_back(static_cast<float>(c.desired[i]));
      r.nominal.push_back(static_cast<float>(c.nominal[i]));
      r.safe.push_back(static_cast<float>(c.safe[i]));
      r.opinion.push_back(static_cast<float>(c.opinion[i]));
      r.mode.push_back(c.mode[i]);
    } else {  // the final state: no new commands; repeat the last, mark arrivals
      const float h = static_cast<float>(st.heading[i]);
      r.desired.push_back(have_prev ? r.desired[prev + i] : h);
      r.nominal.push_back(have_prev ? r.nominal[prev + i] : h);
      r.safe.push_back(have_prev ? r.safe[prev + i] : h);
      r.opinion.push_back(have_prev ? r.opinion[prev + i] : 0.0f);
      r.mode.push_back(st.arrived[i] ? Mode::arrived
                                     : have_prev ? r.mode[prev + i] : Mode::cruising);
    }
  }
  if (step) {
    // The step's pairs; their opinions are the ones in `st` when the pair already
    // existed, neutral when it is new.
    const PairCommands& pc = step->pair;
    for (std::size_t k = 0; k < pc.aircraft.size(); ++k) {
      const AircraftPair& pair = pc.aircraft[k];
      RecordedPair p;
      p.i = pair.first, p.j = pair.second;
      const PairCommand& cmd = pc.command[k];
      p.opinion_active = cmd.attention[0] > 0.0 || cmd.attention[1] > 0.0;
      if (kept == PairsKept::opinion_active && !p.opinion_active) continue;
      const auto it = std::lower_bound(
          st.pairs.begin(), st.pairs.end(), pair,
          [](const PairState& a, const AircraftPair& b) { return std::pair(a.i, a.j) < b; });
      if (it != st.pairs.end() && it->i == p.i && it->j == p.j)
        p.z_i = static_cast<float>(it->z[0]), p.z_j = static_cast<float>(it->z[1]);
      p.arc_i = cmd.arc[0], p.arc_j = cmd.arc[1];
      r.pairs.push_back(p);
    }
  } else if (kept == PairsKept::all) {
    for (const PairState& ps : st.pairs) {
      RecordedPair p;
      p.i = ps.i, p.j = ps.j;
      p.z_i = static_cast<float>(ps.z[0]), p.z_j = static_cast<float>(ps.z[1]);
      r.pairs.push_back(p);
    }
  }
  r.pair_begin.push_back(static_cast<int>(r.pairs.size()));
}

namespace {

// The per-aircraft float columns of a recording (mode is the one of another type).
std::array<std::vector<float>*, 7> float_columns(Recording& r) {
  return {&r.x, &r.y, &r.heading, &r.desired, &r.nominal, &r.safe, &r.opinion};
}

}  // namespace

void keep_frames(Recording& r, std::size_t frames) {
  if (frames >= r.frames()) return;
  const std::size_t values = frames * r.aircraft;
  r.time.resize(frames);
  for (std::vector<float>* v : float_columns(r)) v->resize(values);
  r.mode.resize(values);
  r.pair_begin.resize(frames + 1);
  r.pairs.resize(static_cast<std::size_t>(r.pair_begin.back()));
}

void thin_frames(Recording& r) {
  const std::size_t frames = r.frames(), n = r.aircraft;
  if (frames < 3) return;
  std::size_t kept = 0;
  std::vector<RecordedPair> pairs;
  for (std::size_t f = 0; f < frames; ++f) {
    if (f % 2 != 0 && f + 1 != frames) continue;
    // In place, moving frame f down to kept < f (frame 0 stays where it is).
    if (kept < f) {
      r.time[kept] = r.time[f];
      for (std::vector<float>* v : float_columns(r))
        std::copy_n(v->begin() + static_cast<std::ptrdiff_t>(f * n), n,
                    v->begin() + static_cast<std::ptrdiff_t>(kept * n));
      std::copy_n(r.mode.begin() + static_cast<std::ptrdiff_t>(f * n), n,
                  r.mode.begin() + static_cast<std::ptrdiff_t>(kept * n));
    }
    const int begin = r.pair_begin[f], end = r.pair_begin[f + 1];
    r.pair_begin[kept] = static_cast<int>(pairs.size());
    pairs.insert(pairs.end(), r.pairs.begin() + begin, r.pairs.begin() + end);
    ++kept;
  }
  r.pair_begin[kept] = static_cast<int>(pairs.size());
  r.pairs = std::move(pairs);
  keep_frames(r, kept);
}

RecordedRun record_run(const Scenario& s, double interval) {
  Recorder rec(s, interval);
  RunResult result = run(
      s, [&](const State& before, const StepOutput& o) { rec.observe(before, o); }, 1, {},
      [&](std::int64_t, double time) { return rec.due_at(time); });
  rec.finish(result.final_state);
  return {std::move(rec.recording()), std::move(result.summary)};
}

}  // namespace sidestep
