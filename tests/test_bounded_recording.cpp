// The bounded recording render streams with: memory capped however long the run,
// thinned history in time order with frame 0 and the newest, the drawn frame's pairs,
// and whole-run extents equal to those of the full recording.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/bounded_recording.h"
#include "core/recording.h"
#include "core/run.h"
#include "scenario_fixture.h"

namespace sidestep {
namespace {

using testing::shipped;

// Bytes the recording's vectors hold (capacity, not size): what it costs in memory.
std::size_t bytes_held(const Recording& r) {
  std::size_t b = r.time.capacity() * sizeof(double) + r.mode.capacity() * sizeof(Mode) +
                  r.pair_begin.capacity() * sizeof(int) + r.pairs.capacity() * sizeof(RecordedPair);
  for (const auto* v : {&r.x, &r.y, &r.heading, &r.desired, &r.nominal, &r.safe, &r.opinion})
    b += v->capacity() * sizeof(float);
  return b;
}

std::size_t pairs_of(const Recording& r, std::size_t f) {
  return static_cast<std::size_t>(r.pair_begin[f + 1] - r.pair_begin[f]);
}

// Frame f of a equals frame g of b, every value and pair.
void expect_same_frame(const Recording& a, std::size_t f, const Recording& b, std::size_t g,
                       bool with_pairs) {
  ASSERT_EQ(a.aircraft, b.aircraft);
  EXPECT_EQ(a.time[f], b.time[g]);
  for (std::size_t i = 0; i < a.aircraft; ++i) {
    const std::size_t p = a.at(f, i), q = b.at(g, i);
    EXPECT_EQ(a.x[p], b.x[q]);
    EXPECT_EQ(a.y[p], b.y[q]);
    EXPECT_EQ(a.heading[p], b.heading[q]);
    EXPECT_EQ(a.desired[p], b.desired[q]);
    EXPECT_EQ(a.nominal[p], b.nominal[q]);
    EXPECT_EQ(a.safe[p], b.safe[q]);
    EXPECT_EQ(a.opinion[p], b.opinion[q]);
    EXPECT_EQ(a.mode[p], b.mode[q]);
  }
  if (!with_pairs) return;
  ASSERT_EQ(pairs_of(a, f), pairs_of(b, g)) << "at t = " << a.time[f];
  for (int k = 0; k < a.pair_begin[f + 1] - a.pair_begin[f]; ++k) {
    const RecordedPair& p = a.pairs[static_cast<std::size_t>(a.pair_begin[f] + k)];
    const RecordedPair& q = b.pairs[static_cast<std::size_t>(b.pair_begin[g] + k)];
    EXPECT_EQ(p.i, q.i);
    EXPECT_EQ(p.j, q.j);
    EXPECT_EQ(p.z_i, q.z_i);
    EXPECT_EQ(p.arc_i.bearing, q.arc_i.bearing);
    EXPECT_EQ(p.opinion_active, q.opinion_active);
  }
}

// The frame of the full recording at exactly time t.
std::size_t frame_of(const Recording& full, double t) {
  const auto it = std::find(full.time.begin(), full.time.end(), t);
  EXPECT_NE(it, full.time.end()) << "t = " << t << " is not a frame of the full recording";
  return static_cast<std::size_t>(it - full.time.begin());
}

TEST(BoundedRecording, ThinFramesKeepsFrameZeroEveryOtherAndTheNewest) {
  const RecordedRun full = record_run(shipped("blocking.toml"), 1.0);
  for (std::size_t frames : {3u, 4u, 7u, 8u}) {
    Recording r = full.recording;
    keep_frames(r, frames);
    thin_frames(r);
    ASSERT_EQ(r.frames(), frames / 2 + 1) << frames;
    for (std::size_t f = 0; f + 1 < r.frames(); ++f)
      expect_same_frame(r, f, full.recording, 2 * f, true);
    expect_same_frame(r, r.frames() - 1, full.recording, frames - 1, true);
    EXPECT_EQ(r.pair_begin.size(), r.frames() + 1);
    EXPECT_EQ(static_cast<std::size_t>(r.pair_begin.back()), r.pairs.size());
  }
}

// Recorded every step (dt = 0.01 s) of a ~33 s run: ~3,300 frames through a cap of 64.
TEST(BoundedRecording, MemoryStaysUnderTheCapHoweverLongTheRun) {
  const Scenario s = shipped("blocking.toml");
  const HistoryLimits limits{64, false, kInf};
  BoundedRecorder rec(s, s.sim.dt, limits);
  std::size_t most_frames = 0, most_bytes = 0, steps = 0;
  RunResult result = run(s, [&](const State& before, const StepOutput& o) {
    rec.observe(before, o);
    const Recording& r = rec.recording();
    most_frames = std::max(most_frames, r.frames());
    most_bytes = std::max(most_bytes, bytes_held(r));
    // Older frames keep no pairs: all of them are the newest frame's.
    EXPECT_EQ(r.pairs.size(), pairs_of(r, r.frames() - 1));
    ++steps;
  });
  rec.finish(result.final_state);
  ASSERT_GT(steps, 3000u);
  EXPECT_LE(most_frames, limits.max_frames);
  // Every frame sampled counts in the extent, thinned or not.
  EXPECT_EQ(rec.extent().frames, record_run(s, s.sim.dt).recording.frames());
  EXPECT_GT(rec.extent().frames, 3000u);
  // A frame is 8 bytes of time and 29 of values per aircraft; vectors at most double.
  const std::size_t frame_bytes = 8 + s.aircraft.size() * (7 * sizeof(float) + sizeof(Mode)) + 4;
  EXPECT_LE(most_bytes, 2 * (limits.max_frames + 1) * frame_bytes + 64 * sizeof(RecordedPair));
}

TEST(BoundedRecording, ThinnedHistoryIsTheFullRecordingsFramesEvenlySpaced) {
  const Scenario s = shipped("blocking.toml");
  const RecordedRun full = record_run(s, 0.01);
  const Recording& f = full.recording;
  StreamedRun streamed(s, 0.01, {50, false, kInf});
  for (double t = 0.0; t < f.end_time() + 1.0; t += 0.37) {
    streamed.advance_to(t);
    const Recording& r = streamed.recording();
    ASSERT_GE(r.frames(), 1u);
    ASSERT_LE(r.frames(), 50u);
    EXPECT_EQ(r.time[0], 0.0);
    // The newest frame is the one drawn at t, with its pairs.
    expect_same_frame(r, r.frames() - 1, f, f.frame_at(t), true);
    const std::size_t newest = frame_of(f, r.time.back());
    double spacing = 0.0;
    for (std::size_t k = 0; k + 1 < r.frames(); ++k) {
      expect_same_frame(r, k, f, frame_of(f, r.time[k]), false);
      EXPECT_LT(r.time[k], r.time[k + 1]);
      // Uniform, but for the newest frame (and, once over, the one before the final).
      if (k + 2 + (streamed.done() ? 1 : 0) < r.frames()) {
        const std::size_t step = frame_of(f, r.time[k + 1]) - frame_of(f, r.time[k]);
        if (k == 0) spacing = static_cast<double>(step);
        EXPECT_EQ(static_cast<double>(step), spacing) << "t = " << t << " frame " << k;
      }
    }
    EXPECT_LE(newest, f.frames() - 1);
  }
  EXPECT_TRUE(streamed.done());
  EXPECT_EQ(streamed.recording().time.back(), f.end_time());
}

TEST(BoundedRecording, ExtentAndSummaryAreTheWholeRunsWhateverIsKept) {
  const Scenario s = shipped("eight.toml");
  const RecordedRun full = record_run(s, 0.02);
  const Recording& f = full.recording;
  for (const double keep_until : {-kInf, 0.0, 7.3, kInf}) {
    StreamedRun streamed(s, 0.02, {40, false, keep_until});
    streamed.advance_to(kInf);
    const RunExtent& e = streamed.extent();
    ASSERT_FALSE(e.empty);
    EXPECT_EQ(e.min_x, *std::min_element(f.x.begin(), f.x.end()));
    EXPECT_EQ(e.max_x, *std::max_element(f.x.begin(), f.x.end()));
    EXPECT_EQ(e.min_y, *std::min_element(f.y.begin(), f.y.end()));
    EXPECT_EQ(e.max_y, *std::max_element(f.y.begin(), f.y.end()));
    float z = 0.0f;
    for (float v : f.opinion) z = std::max(z, std::abs(v));
    EXPECT_EQ(e.largest_opinion, z);
    EXPECT_GT(z, 0.1f) << "the eight's opinions never moved: the test would prove nothing";
    EXPECT_EQ(e.end_time, f.end_time());
    EXPECT_EQ(e.frames, f.frames());
    EXPECT_EQ(streamed.finish().steps, full.summary.steps);
    EXPECT_EQ(streamed.finish().longest_blocking, full.summary.longest_blocking);
    // Kept: the frames up to keep_until, the last of them with its pairs.
    const Recording& r = streamed.recording();
    if (keep_until < 0.0) {
      EXPECT_EQ(r.frames(), 0u);
      continue;
    }
    EXPECT_LE(r.time.back(), keep_until + 1e-9);
    expect_same_frame(r, r.frames() - 1, f, f.frame_at(keep_until), true);
  }
}

TEST(BoundedRecording, OlderFramesKeepTheirActivePairsForTheFigure) {
  const Scenario s = shipped("blocking.toml");
  const RecordedRun full = record_run(s, 0.02);
  const Recording& f = full.recording;
  StreamedRun streamed(s, 0.02, {100000, true, kInf});  // no thinning
  streamed.advance_to(kInf);
  const Recording& r = streamed.recording();
  ASSERT_EQ(r.frames(), f.frames());
  std::size_t active = 0;
  for (std::size_t k = 0; k + 1 < r.frames(); ++k) {
    std::size_t want = 0;
    for (int q = f.pair_begin[k]; q < f.pair_begin[k + 1]; ++q) want += f.pairs[static_cast<std::size_t>(q)].opinion_active;
    EXPECT_EQ(pairs_of(r, k), want) << "frame " << k;
    for (int q = r.pair_begin[k]; q < r.pair_begin[k + 1]; ++q)
      EXPECT_TRUE(r.pairs[static_cast<std::size_t>(q)].opinion_active);
    active += want;
  }
  EXPECT_GT(active, 0u);
  expect_same_frame(r, r.frames() - 1, f, f.frames() - 1, true);
}

TEST(BoundedRecording, ARunSteppedInPiecesIsTheRunBitForBit) {
  const Scenario s = shipped("eight.toml");
  const RunResult whole = run(s);
  SteppedRun pieces(s);
  for (double t = 0.0; !pieces.done(); t += 1.7) pieces.advance_to(t);
  const RunResult r = pieces.take();
  EXPECT_EQ(r.final_state.time, whole.final_state.time);
  EXPECT_EQ(r.final_state.x, whole.final_state.x);
  EXPECT_EQ(r.final_state.heading, whole.final_state.heading);
  EXPECT_EQ(r.summary.steps, whole.summary.steps);
  EXPECT_EQ(r.summary.min_separation, whole.summary.min_separation);
  EXPECT_EQ(r.summary.warnings, whole.summary.warnings);
  ASSERT_EQ(r.summary.aircraft.size(), whole.summary.aircraft.size());
  for (std::size_t i = 0; i < r.summary.aircraft.size(); ++i)
    EXPECT_EQ(r.summary.aircraft[i].flight_time, whole.summary.aircraft[i].flight_time);
}

// The cap render relies on for ring-1000 (docs/rendering.md): bounded per aircraft,
// never thinning a small scenario.
TEST(BoundedRecording, HistoryFramesBoundAircraftFrames) {
  for (std::size_t n : {250u, 1000u, 10000u}) EXPECT_LE(history_frames(n) * n, 2e6) << n;
  EXPECT_GE(history_frames(1000), 1000u);
  EXPECT_EQ(history_frames(100000), 64u);  // scenarios/crowd-100k.toml: 6.4e6 aircraft-frames
  EXPECT_GE(history_frames(8) * 0.02, 3600.0);  // an hour of the eight at 50 frames a second
  EXPECT_GE(history_frames(0), 64u);
}

}  // namespace
}  // namespace sidestep
