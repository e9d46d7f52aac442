#pragma once
// What an aircraft is doing at the moment shown (the scrubbed time, or now): the
// inspector's live readout, read from the recorded history.
#include <cstddef>

#include "core/step_output.h"
#include "live_run.h"

namespace sidestep::editor {

struct LiveValues {
  bool valid = false;         // false: no run recorded for this aircraft
  double time = 0.0;          // s
  Vec2 position{0.0, 0.0};    // m
  Mode mode = Mode::cruising;
  double opinion = 0.0;       // z steering the nominal heading (E10)
  double attention = 0.0;     // u, 1/s (E9)
  double heading = 0.0, desired = 0.0, nominal = 0.0, safe = 0.0;  // rad
  int nearest = -1;           // the closest other aircraft still flying; -1: none
  double nearest_distance = 0.0;  // m, centre to centre
};

LiveValues live_values(const LiveRun& r, std::size_t aircraft);

}  // namespace sidestep::editor
