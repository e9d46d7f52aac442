#pragma once
// Export to video through the offscreen path: the `sidestep render` executable runs
// on a temporary copy of the scenario in a background process, reporting each frame
// (render --progress-lines), so that the editor can show frames done, total and ETA.
#include <atomic>
#include <chrono>
#include <mutex>
#include <string>
#include <thread>

#include "core/params.h"

namespace sidestep::editor {

struct VideoExport {
  std::thread worker;
  std::atomic<bool> running{false};
  std::atomic<long> frames_done{0}, frames_total{0};  // total 0: still simulating
  std::atomic<int> pid{0};                             // of sidestep render, while it runs
  std::chrono::steady_clock::time_point started;
  std::atomic<double> first_frame_at{-1.0};           // s after started; -1: none yet
  std::string out;        // the file being written (set before the worker starts)
  std::mutex mutex;
  std::string result;     // guarded by mutex: the last outcome, for the status line
  bool result_is_error = false;
  bool cancelled = false; // guarded by mutex
  VideoExport() = default;
  VideoExport(const VideoExport&) = delete;
  VideoExport& operator=(const VideoExport&) = delete;
  ~VideoExport();
};

struct ExportProgress {
  long done = 0, total = 0;  // frames; total 0: the runs are still being simulated
  double elapsed = 0.0;      // s
  double remaining = -1.0;   // s, estimated; negative: not known yet
};

// Starts the export; returns an error message if it could not start.
struct VideoSettings {
  bool compare = true;             // filter only vs opinions, side by side
  int width = 1280, height = 720;  // px
};

std::string start_video_export(VideoExport& v, const std::string& sidestep_binary,
                               const Scenario& s, const std::string& out, const VideoSettings& settings);
ExportProgress export_progress(const VideoExport& v);
// Stops a running export (its output is not written).
void cancel_video_export(VideoExport& v);
// Moves a finished export's outcome into message; returns true when there was one.
bool take_video_result(VideoExport& v, std::string& message, bool& is_error);

}  // namespace sidestep::editor
