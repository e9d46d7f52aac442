#include "live_recording.h"

#include <algorithm>
#include <cmath>

namespace sidestep::editor {

void append_frame(Recording& r, const State& st, const StepWork* work) {
  const std::size_t n = r.aircraft;
  const bool have_prev = r.frames() > 0;
  const std::size_t prev = have_prev ? r.at(r.frames() - 1, 0) : 0;
  if (r.pair_begin.empty()) r.pair_begin.push_back(0);
  r.time.push_back(st.time);
  for (std::size_t i = 0; i < n; ++i) {
    const float h = static_cast<float>(st.heading[i]);
    r.x.push_back(static_cast<float>(st.x[i]));
    r.y.push_back(static_cast<float>(st.y[i]));
    r.heading.push_back(h);
    if (work) {
      const Commands& c = work->commands;
      r.desired.push_back(static_cast<float>(c.desired[i]));
      r.nominal.push_back(static_cast<float>(c.nominal[i]));
      r.safe.push_back(static_cast<float>(c.safe[i]));
      r.opinion.push_back(static_cast<float>(c.opinion[i]));
      r.mode.push_back(c.mode[i]);
    } else {
      r.desired.push_back(have_prev ? r.desired[prev + i] : h);
      r.nominal.push_back(have_prev ? r.nominal[prev + i] : h);
      r.safe.push_back(have_prev ? r.safe[prev + i] : h);
      r.opinion.push_back(have_prev ? r.opinion[prev + i] : 0.0f);
      r.mode.push_back(st.arrived[i] ? Mode::arrived : have_prev ? r.mode[prev + i] : Mode::cruising);
    }
  }
  const bool all_pairs = n <= kAllPairsUpTo;
  if (work) {
    const PairCommands& pc = work->pair;
    for (std::size_t k = 0; k < work->pairs.size(); ++k) {
      RecordedPair p;
      p.i = work->pairs[k].first, p.j = work->pairs[k].second;
      p.opinion_active = pc.attention_i[k] > 0.0 || pc.attention_j[k] > 0.0;
      if (!all_pairs && !p.opinion_active) continue;
      const auto it = std::lower_bound(
          st.pairs.begin(), st.pairs.end(), work->pairs[k],
          [](const PairState& a, const AircraftPair& b) { return std::pair(a.i, a.j) < b; });
      if (it != st.pairs.end() && it->i == p.i && it->j == p.j)
        p.z_i = static_cast<float>(it->z[0]), p.z_j = static_cast<float>(it->z[1]);
      p.arc_i = pc.arc_i[k], p.arc_j = pc.arc_j[k];
      r.pairs.push_back(p);
    }
  } else if (all_pairs) {
    for (const PairState& ps : st.pairs) {
      RecordedPair p;
      p.i = ps.i, p.j = ps.j;
      p.z_i = static_cast<float>(ps.z[0]), p.z_j = static_cast<float>(ps.z[1]);
      r.pairs.push_back(p);
    }
  }
  r.pair_begin.push_back(static_cast<int>(r.pairs.size()));
}

void keep_frames(Recording& r, std::size_t frames) {
  if (frames >= r.frames()) return;
  const std::size_t values = frames * r.aircraft;
  r.time.resize(frames);
  for (auto* v : {&r.x, &r.y, &r.heading, &r.desired, &r.nominal, &r.safe, &r.opinion})
    v->resize(values);
  r.mode.resize(values);
  r.pair_begin.resize(frames + 1);
  r.pairs.resize(static_cast<std::size_t>(r.pair_begin.back()));
}

Recording preview_recording(const Scenario& s) {
  Recording r;
  r.aircraft = s.aircraft.size();
  State st;
  for (const AircraftDef& a : s.aircraft) {
    st.x.push_back(a.start[0]);
    st.y.push_back(a.start[1]);
    st.heading.push_back(a.heading.value_or(std::atan2(a.target[1] - a.start[1], a.target[0] - a.start[0])));
    st.arrived.push_back(0);
  }
  append_frame(r, st, nullptr);
  return r;
}

}  // namespace sidestep::editor
