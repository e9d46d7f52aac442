#pragma once
// A one-line progress bar on stderr, drawn only when stderr is a terminal.
#include <cstdio>
#include <string>

namespace sidestep::app {

class ProgressBar {
 public:
  ProgressBar(std::string what, long total);
  ~ProgressBar();
  void update(long done);

 private:
  std::string what_;
  long total_;
  int last_percent_ = -1;
  bool enabled_;
};

}  // namespace sidestep::app
