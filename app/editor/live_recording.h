#pragma once
// Growing and cutting a core Recording as the live run goes: core's Recorder only
// appends a finished run, while the editor also drops frames (scrub back, then play)
// and keeps its newest frame provisional until the next step decides its commands.
#include <cstddef>

#include "core/recording.h"

namespace sidestep::editor {

// Frame k: the state and, when work is given, the commands decided from it.
// Without work (the newest state) the last commands are repeated. Pairs: all of them
// for up to kAllPairsUpTo aircraft, else only those whose opinions are active.
void append_frame(Recording& r, const State& st, const StepWork* work);
void keep_frames(Recording& r, std::size_t frames);
// One frame with every aircraft at its start, heading for its target: what the map
// shows when the scenario cannot run.
Recording preview_recording(const Scenario& s);

inline constexpr std::size_t kAllPairsUpTo = 50;

}  // namespace sidestep::editor
