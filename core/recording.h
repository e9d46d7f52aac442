#pragma once
// A plain-data recording of a run, sampled in time: what the renderer (trails, the
// opinion plot) and the editor's timeline need. No GL. Frame k holds the state at
// time[k] and the commands decided from it; the last frame is the final state.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "metrics.h"
#include "params.h"
#include "state.h"
#include "step_output.h"

namespace sidestep {

// One encounter pair in one frame.
struct RecordedPair {
  int i = 0, j = 0;
  float z_i = 0.0f, z_j = 0.0f;          // opinions of i and of j
  UnsafeArc arc_i, arc_j;                // i's unsafe arc against j, and j's against i
  bool opinion_active = false;           // either side paid attention (E9 > 0)
};

struct Recording {
  std::size_t aircraft = 0;
  std::vector<double> time;  // s, one per frame
  // Per frame and aircraft, index frame * aircraft + i (see at()).
  std::vector<float> x, y;                          // m
  std::vector<float> heading, desired, nominal, safe;  // rad
  std::vector<float> opinion;                       // z steering the nominal heading
  std::vector<Mode> mode;
  std::vector<int> pair_begin;  // frames + 1 offsets into pairs
  std::vector<RecordedPair> pairs;

  std::size_t frames() const { return time.size(); }
  std::size_t at(std::size_t frame, std::size_t i) const { return frame * aircraft + i; }
  // The last frame at or before t (frame 0 before the start).
  std::size_t frame_at(double t) const;
  double end_time() const { return time.empty() ? 0.0 : time.back(); }
};

enum class PairsKept { all, opinion_active };

// Append one frame: the state st and, when step is given, what was decided from it;
// without step (a final or not yet stepped state) the last commands are repeated.
// PairsKept::opinion_active stores only pairs whose opinions are active (crowds).
void append_frame(Recording& r, const State& st, const StepOutput* step,
                  PairsKept kept = PairsKept::all);

// Keeps the first `frames` frames (and their pairs), dropping the later ones.
void keep_frames(Recording& r, std::size_t frames);
// Keeps frame 0, every other frame after it (2, 4, ...) and the newest frame, with
// their pairs: about half the frames, still in time order.
void thin_frames(Recording& r);

// Builds a recording step by step: feed it every step's (before, output) from a run's
// observer, then finish() with the final state. Frames are kept every interval
// seconds (0: every step).
class Recorder {
 public:
  Recorder(const Scenario& s, double interval);
  void observe(const State& before, const StepOutput& step);
  // Whether observe() takes a frame of this state (the next on the interval grid).
  bool due(const State& before) const { return due_at(before.time); }
  bool due_at(double time) const { return !finished_ && time + 1e-9 >= next_time_; }  // s
  void finish(const State& final_state);
  Recording& recording() { return rec_; }
  const Recording& recording() const { return rec_; }

 private:
  Recording rec_;
  double interval_;
  double next_time_ = 0.0;
  bool finished_ = false;
};

struct RecordedRun {
  Recording recording;
  Summary summary;
};

// Run the scenario and record it every interval seconds.
RecordedRun record_run(const Scenario& s, double interval);

}  // namespace sidestep
