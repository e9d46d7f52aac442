#pragma once
// Progress of a long command on stderr: a bar redrawn in place when stderr is a
// terminal, nothing when it is not (logs, pipes) or under --quiet, and one line
// "progress DONE/TOTAL" per update when asked for (render --progress-lines: the
// editor's video export reads them).
#include <chrono>
#include <cstdio>
#include <string>

namespace sidestep::app {

enum class ProgressStyle { off, bar, lines };

// off under quiet; lines when asked for; otherwise a bar on a terminal only.
ProgressStyle progress_style(bool quiet, bool lines = false);

class ProgressBar {
 public:
  ProgressBar(std::string what, long total, ProgressStyle style);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  void update(long done);

 private:
  std::string what_;
  long total_;
  ProgressStyle style_;
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace sidestep::app
