#pragma once
// The main loop, shaped like Dear ImGui's example_glfw_opengl3: poll, new frame, UI,
// render, swap.
#include <string>

#include "script.h"

namespace sidestep::editor {

struct AppConfig {
  std::string scenario_path;     // "" : a new scenario
  std::string screenshot_path;   // "" : none
  long long frames = -1;         // stop after this many frames; -1: run until quit
  Script script;
  bool has_script = false;
  int width = 1400, height = 900;  // px, window size (at scale 1 unless exact_size)
  bool exact_size = false;       // --size: exactly these pixels
  float ui_scale = 0.0f;         // --scale; 0: the window's content scale
  bool play = false;             // start the simulation at once
  bool stats = false;            // print frame-time statistics at exit
  bool headless = false;         // screenshot or script: no prompts, exit codes matter
};

// Returns the process exit code: 0, 1 (a script expectation failed), 2 (bad input).
int run_app(const AppConfig& config);

}  // namespace sidestep::editor
