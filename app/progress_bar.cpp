#include "progress_bar.h"

#include <unistd.h>

namespace sidestep::app {

ProgressStyle progress_style(bool quiet, bool lines) {
  if (quiet) return ProgressStyle::off;
  if (lines) return ProgressStyle::lines;
  return ::isatty(STDERR_FILENO) == 1 ? ProgressStyle::bar : ProgressStyle::off;
}

ProgressBar::ProgressBar(std::string what, long total, ProgressStyle style)
    : what_(std::move(what)), total_(total > 0 ? total : 1), style_(style) {}

ProgressBar::~ProgressBar() {
  if (style_ == ProgressStyle::bar && last_percent_ >= 0) std::fputc('\n', stderr);
}

void ProgressBar::update(long done) {
  if (style_ == ProgressStyle::off) return;
  if (style_ == ProgressStyle::lines) {
    std::fprintf(stderr, "progress %ld/%ld\n", done, total_);
    std::fflush(stderr);
    return;
  }
  const int percent = static_cast<int>(100 * done / total_);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  constexpr int kWidth = 30;
  const int filled = percent * kWidth / 100;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  char eta[32] = "";
  if (done > 0 && done < total_)
    std::snprintf(eta, sizeof eta, ", %.0f s left",
                  elapsed * static_cast<double>(total_ - done) / static_cast<double>(done));
  std::fprintf(stderr, "\r%s [%.*s%*s] %3d%% (%ld/%ld%s)   ", what_.c_str(), filled,
               "##############################", kWidth - filled, "", percent, done, total_, eta);
  std::fflush(stderr);
}

}  // namespace sidestep::app
