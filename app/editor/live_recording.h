#pragma once
// Growing a core Recording as the live run goes (core's keep_frames cuts it when the
// editor scrubs back, then plays); its newest frame is provisional until the next
// step decides its commands.
#include <cstddef>

#include "core/recording.h"

namespace sidestep::editor {

// core's append_frame, keeping all pairs for up to kAllPairsUpTo aircraft and only
// those whose opinions are active beyond.
void append_live_frame(Recording& r, const State& st, const StepOutput* step);
// One frame with every aircraft at its start, heading for its target: what the map
// shows when the scenario cannot run.
Recording preview_recording(const Scenario& s);

inline constexpr std::size_t kAllPairsUpTo = 50;

}  // namespace sidestep::editor
