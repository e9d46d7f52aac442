#include "live_recording.h"

#include <algorithm>
#include <cmath>

namespace sidestep::editor {

void append_live_frame(Recording& r, const State& st, const StepOutput* step) {
  sidestep::append_frame(r, st, step,
                         r.aircraft <= kAllPairsUpTo ? PairsKept::all : PairsKept::opinion_active);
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
  append_live_frame(r, st, nullptr);
  return r;
}

}  // namespace sidestep::editor
