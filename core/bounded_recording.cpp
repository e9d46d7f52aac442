#include "bounded_recording.h"

#include <algorithm>
#include <cmath>

namespace sidestep {

namespace {

constexpr double kAircraftFrames = 2e6;  // kept per run (7 floats and a mode each)
constexpr std::size_t kLeastFrames = 64;  // even for 100,000 aircraft (190 MB)

void extend(RunExtent& e, const Recording& r, std::size_t f) {
  for (std::size_t i = 0; i < r.aircraft; ++i) {
    const std::size_t a = r.at(f, i);
    const float x = r.x[a], y = r.y[a];
    if (e.empty) e.min_x = e.max_x = x, e.min_y = e.max_y = y, e.empty = false;
    e.min_x = std::min(e.min_x, x), e.max_x = std::max(e.max_x, x);
    e.min_y = std::min(e.min_y, y), e.max_y = std::max(e.max_y, y);
    e.largest_opinion = std::max(e.largest_opinion, std::abs(r.opinion[a]));
  }
  e.end_time = r.time[f];
  ++e.frames;
}

// Drops frame f's pairs, all or those whose opinions are not active.
void drop_pairs(Recording& r, std::size_t f, bool keep_active) {
  const auto first = r.pairs.begin() + r.pair_begin[f];
  const auto last = r.pairs.begin() + r.pair_begin[f + 1];
  const auto kept_end =
      keep_active ? std::remove_if(first, last, [](const RecordedPair& p) { return !p.opinion_active; })
                  : first;
  const int removed = static_cast<int>(last - kept_end);
  if (removed == 0) return;
  r.pairs.erase(kept_end, last);
  for (std::size_t g = f + 1; g < r.pair_begin.size(); ++g) r.pair_begin[g] -= removed;
}

}  // namespace

std::size_t history_frames(std::size_t aircraft) {
  const double frames = kAircraftFrames / static_cast<double>(std::max<std::size_t>(aircraft, 1));
  return std::max(kLeastFrames, static_cast<std::size_t>(frames));
}

BoundedRecorder::BoundedRecorder(const Scenario& s, double interval, const HistoryLimits& limits)
    : recorder_(s, interval), limits_(limits) {
  limits_.max_frames = std::max<std::size_t>(limits_.max_frames, 3);  // frame 0, one, the newest
}

void BoundedRecorder::observe(const State& before, const StepOutput& step) {
  if (!recorder_.due(before)) return;
  if (before.time <= limits_.keep_until + 1e-9) pop_provisional();
  recorder_.observe(before, step);
  took_frame();
}

void BoundedRecorder::finish(const State& final_state) {
  if (finished_) return;
  finished_ = true;
  // The provisional frame stays: the final frame repeats its commands, as Recorder's.
  recorder_.finish(final_state);
  took_frame();
}

void BoundedRecorder::pop_provisional() {
  if (!provisional_) return;
  Recording& r = recorder_.recording();
  keep_frames(r, r.frames() - 1);
  provisional_ = false;
}

void BoundedRecorder::took_frame() {
  Recording& r = recorder_.recording();
  const std::size_t f = r.frames() - 1;
  const std::size_t sample = extent_.frames;  // this frame's index among all sampled
  extend(extent_, r, f);
  if (r.time[f] > limits_.keep_until + 1e-9) {  // counted, not kept
    keep_frames(r, f);
    return;
  }
  if (f > 0) drop_pairs(r, f - 1, limits_.older_active_pairs);
  if (r.frames() > limits_.max_frames) {
    thin_frames(r);
    stride_ *= 2;
  }
  provisional_ = sample % stride_ != 0;
}

StreamedRun::StreamedRun(const Scenario& s, double interval, const HistoryLimits& limits)
    : run_(s), recorder_(s, interval, limits) {}

void StreamedRun::advance_to(double t) {
  run_.advance_to(
      t, [&](const State& before, const StepOutput& o) { recorder_.observe(before, o); }, {},
      [&](std::int64_t, double time) { return recorder_.due_at(time); });
  if (run_.done() && run_.state().time <= t + 1e-9) recorder_.finish(run_.state());
}

}  // namespace sidestep
