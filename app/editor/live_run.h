#pragma once
// The simulation behind the editor: the live run, a filter-only "ghost" run stepped
// in lockstep, and the recorded history that the timeline scrubs through.
//
// Edits while running: a change of the aircraft set, a start, an initial heading,
// dt or the seed restarts the run at t = 0 (the old state no longer matches the
// scenario); any other change (targets, bias, speed, every model and opinion gain)
// continues from the moment shown, with the history after it dropped. Aircraft moved
// by hand (perturbation.h) are applied at their step, in both runs.
//
// Playing from a moment of the history (scrubbed back, or after the end) replays the
// recording, then simulates on from its end: nothing recorded is thrown away.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/params.h"
#include "core/recording.h"
#include "core/simulation.h"
#include "core/state.h"
#include "perturbation.h"

namespace sidestep::editor {

// The recorded history: frame k holds the state before a step and the commands
// decided from it; the newest frame is the current state, provisional until the
// next step. One frame every steps_per_sample steps.
struct RunHistory {
  Recording live, ghost;              // the ghost: the same scenario, opinions off
  std::vector<float> attention;       // 1/s, live run, [frame * aircraft + i]
  std::vector<std::int64_t> step;     // step number of each frame
  int steps_per_sample = 1;
  std::size_t samples() const { return live.frames(); }
  std::size_t aircraft() const { return live.aircraft; }
};

// Full states every few samples, so that playing from a scrubbed moment is exact.
struct Keyframe {
  std::size_t sample = 0;
  State live, ghost;
};

struct LiveRun {
  Scenario scenario, ghost_scenario;  // ghost: the same with opinions off
  std::vector<Perturbation> moves;    // the document's, applied at their steps
  State state, ghost;
  StepWork work, ghost_work;
  RunHistory history;
  std::vector<Keyframe> keyframes;
  std::size_t samples_per_keyframe = 20;
  std::string problem;     // why the scenario cannot run; "" when it can
  bool playing = false;
  double speed = 2.0;      // simulated seconds per wall-clock second
  double debt = 0.0;       // s of simulated time owed to the wall clock
  bool lagging = false;    // the last frame could not keep up with the speed
  bool ghost_on = true;    // step and record the ghost (off for crowds: it doubles the cost)
  long long view = -1;     // sample shown; -1: follow the newest (playing: replaying)
  std::uint64_t generation = ~0ull;  // document generation the run follows
};

// The simulation cannot go on: all arrived, the time limit, or it cannot run.
bool finished(const LiveRun& r);
std::size_t shown_sample(const LiveRun& r);
double shown_time(const LiveRun& r);     // s
double recorded_time(const LiveRun& r);  // s, the newest frame's

// Follow an edited scenario and its moves (restart or continue, see above).
void sync_scenario(LiveRun& r, const Scenario& s, const std::vector<Perturbation>& moves);
void restart(LiveRun& r);
// One sample on: the next recorded one while replaying, else one simulated.
void step_once(LiveRun& r);
// Play for a frame of wall_dt seconds, spending at most budget_s of wall time.
void advance(LiveRun& r, double wall_dt, double budget_s);
// Play from the moment shown; at the end of a finished run, replay from t = 0.
void set_playing(LiveRun& r, bool playing);
void scrub_to(LiveRun& r, std::size_t sample);

// The longest unbroken run of recorded samples in blocking mode, of the live run: its
// aircraft (-1: nobody blocked) and first sample, the first such run on a tie. Sampled:
// with several steps per sample it may join spells a short break divides.
struct RecordedSpell {
  int aircraft = -1;
  std::size_t first = 0, samples = 0;
};
RecordedSpell longest_recorded_spell(const RunHistory& h);

}  // namespace sidestep::editor
