#pragma once
// The simulation behind the editor: the live run, a filter-only "ghost" run stepped
// in lockstep, and the recorded history that the timeline scrubs through.
//
// Edits while running: a change of the aircraft set, a start, an initial heading,
// dt or the seed restarts the run at t = 0 (the old state no longer matches the
// scenario); any other change (targets, bias, speed, every model and opinion gain)
// continues from the moment shown, with the history after it dropped.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/params.h"
#include "core/simulation.h"
#include "core/state.h"

namespace sidestep::editor {

// Recorded samples, [sample * aircraft + i], for the live and the ghost run.
struct RunHistory {
  int aircraft = 0;
  int steps_per_sample = 1;
  std::vector<double> time;          // s
  std::vector<std::int64_t> step;
  std::vector<float> x, y, heading;  // m, m, rad
  std::vector<float> opinion, attention;  // z steering the aircraft, 1/s
  std::vector<Mode> mode;
  std::vector<float> ghost_x, ghost_y, ghost_heading;
  std::vector<Mode> ghost_mode;
  std::size_t samples() const { return time.size(); }
};

// Full states every few samples, so that playing from a scrubbed moment is exact.
struct Keyframe {
  std::size_t sample = 0;
  State live, ghost;
};

struct LiveRun {
  Scenario scenario, ghost_scenario;  // ghost: the same with opinions off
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
  long long view = -1;     // sample shown; -1: follow the newest
  std::uint64_t generation = ~0ull;  // document generation the run follows
};

bool finished(const LiveRun& r);
std::size_t shown_sample(const LiveRun& r);

// Follow an edited scenario (restart or continue, see above).
void sync_scenario(LiveRun& r, const Scenario& s);
void restart(LiveRun& r);
void step_once(LiveRun& r);
// Play for a frame of wall_dt seconds, spending at most budget_s of wall time.
void advance(LiveRun& r, double wall_dt, double budget_s);
void set_playing(LiveRun& r, bool playing);
void scrub_to(LiveRun& r, std::size_t sample);

}  // namespace sidestep::editor
