#pragma once
// A recording whose memory does not grow with the run's length, for drawing while
// simulating (render streams its frames, docs/rendering.md). Frames are sampled on
// the interval grid as by Recorder; when more than max_frames are kept, the history
// is thinned to every other frame (frame 0 and the newest always stay, the spacing
// stays uniform), and older frames keep no pairs (a frame's painter reads the pairs
// of the frame it draws) or, for the figure's pair lines, only the opinion-active ones.
#include <cstddef>

#include "params.h"
#include "recording.h"
#include "run.h"

namespace sidestep {

// What the drawing needs of the whole run before its first frame: gathered from
// every frame sampled, kept or thinned away.
struct RunExtent {
  bool empty = true;                         // no position seen yet
  float min_x = 0, min_y = 0, max_x = 0, max_y = 0;  // m, as recorded (float)
  float largest_opinion = 0;                 // the largest |z| recorded
  double end_time = 0.0;                     // s, the newest frame's
  std::size_t frames = 0;                    // frames sampled
};

struct HistoryLimits {
  std::size_t max_frames = 2000;     // frames kept; beyond, the history is thinned
  bool older_active_pairs = false;   // older frames keep their opinion-active pairs
  double keep_until = kInf;          // s; later frames count in the extent, not kept
};

// Frames kept for a run of n aircraft: 2e6 aircraft-frames (~60 MB), at least 64.
// A small scenario's history is never thinned (the eight: 250,000 frames).
std::size_t history_frames(std::size_t aircraft);

class BoundedRecorder {
 public:
  BoundedRecorder(const Scenario& s, double interval, const HistoryLimits& limits);
  void observe(const State& before, const StepOutput& step);
  // Whether observe() would look at the state at time t (s): a frame is due.
  bool due_at(double time) const { return recorder_.due_at(time); }
  void finish(const State& final_state);
  const Recording& recording() const { return recorder_.recording(); }
  const RunExtent& extent() const { return extent_; }

 private:
  void pop_provisional();
  void took_frame();
  Recorder recorder_;
  HistoryLimits limits_;
  RunExtent extent_;
  std::size_t stride_ = 1;  // sampled frames per kept frame of the history
  bool provisional_ = false;  // the newest frame is off the stride: the next replaces it
  bool finished_ = false;
};

// A run and its bounded recording advanced together (render's lock step).
class StreamedRun {
 public:
  // s must outlive the run.
  StreamedRun(const Scenario& s, double interval, const HistoryLimits& limits);
  // Simulates on until the recording's newest frame is the last at or before t (s);
  // the final state is recorded once the run is over and t reaches its end.
  void advance_to(double t);
  bool done() const { return run_.done(); }
  const Recording& recording() const { return recorder_.recording(); }
  const RunExtent& extent() const { return recorder_.extent(); }
  // The run's summary, once it is over (advanced to its end).
  const Summary& finish() { return run_.finish(); }

 private:
  SteppedRun run_;
  BoundedRecorder recorder_;
};

}  // namespace sidestep
