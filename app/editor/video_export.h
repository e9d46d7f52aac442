#pragma once
// Export to video through the offscreen path: the `sidestep render` executable runs
// on a temporary copy of the scenario in a background thread.
#include <atomic>
#include <mutex>
#include <string>
#include <thread>

#include "core/params.h"

namespace sidestep::editor {

struct VideoExport {
  std::thread worker;
  std::atomic<bool> running{false};
  std::mutex mutex;
  std::string result;     // guarded by mutex: the last outcome, for the status line
  bool result_is_error = false;
  VideoExport() = default;
  VideoExport(const VideoExport&) = delete;
  VideoExport& operator=(const VideoExport&) = delete;
  ~VideoExport();
};

// Starts the export; returns an error message if it could not start.
std::string start_video_export(VideoExport& v, const std::string& sidestep_binary,
                               const Scenario& s, const std::string& out, bool compare);
// Moves a finished export's outcome into message; returns true when there was one.
bool take_video_result(VideoExport& v, std::string& message, bool& is_error);

}  // namespace sidestep::editor
