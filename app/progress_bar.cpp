#include "progress_bar.h"

#include <unistd.h>

namespace sidestep::app {

ProgressBar::ProgressBar(std::string what, long total)
    : what_(std::move(what)), total_(total > 0 ? total : 1), enabled_(::isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() {
  if (enabled_ && last_percent_ >= 0) std::fputc('\n', stderr);
}

void ProgressBar::update(long done) {
  if (!enabled_) return;
  const int percent = static_cast<int>(100 * done / total_);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  constexpr int kWidth = 30;
  const int filled = percent * kWidth / 100;
  std::fprintf(stderr, "\r%s [%.*s%*s] %3d%% (%ld/%ld)", what_.c_str(), filled,
               "##############################", kWidth - filled, "", percent, done, total_);
  std::fflush(stderr);
}

}  // namespace sidestep::app
