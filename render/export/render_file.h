#pragma once
// A scenario drawn headless (OSMesa, no display) into a file: one .png frame or the
// paper-style figure, an H.264 .mp4 (through the ffmpeg executable), or a folder of
// numbered PNG frames. `sidestep render` and the Python module's render() both call
// this; what a frame shows is docs/rendering.md.
#include <functional>
#include <optional>
#include <string>

#include "core/params.h"
#include "core/work_limits.h"

namespace sidestep::outputs {

struct RenderRequest {
  std::string out;                  // .png, .mp4, or a folder (see output_kind)
  int width = 1280, height = 720;   // px
  double fps = 30.0;                // video frames per second
  double speed = 1.0;               // simulated seconds per video second
  double hold = 1.0;                // s of video the last frame is held
  std::optional<double> time;       // s, the moment a .png shows, at most the run's
                                    // end (RenderDone::time_past_end); default: the end
  bool compare = false;             // filter only (left) and with opinions (right)
  bool ghost = false;               // the other mode's run drawn faintly behind
  bool figure = false;              // the paper-style figure (.png only)
  std::optional<int> select;        // aircraft whose arcs are drawn; -1: none;
                                    // default 0 with at most 4 aircraft, else none
  std::optional<bool> supersample;  // 2x2; default: yes for .png, no otherwise
  std::optional<double> zoom;       // m: the world shown is the square of this half-side
                                    // around the selected aircraft, following it
};

// The first thing wrong with the request for scenario s, or "". Messages name the
// option as prefix + field ("--width" for the command line, "width" for Python).
std::string check_render_request(const RenderRequest& request, const Scenario& s,
                                 const std::string& prefix);

// "" or why a request that passed check_render_request is too much work for s
// (docs/reliability.md, "Limits"): the flights it simulates, and the pixels it draws,
// frames x width x height (x4 supersampled), the frames bounded by sim.duration.
std::string render_over_limit(const RenderRequest& request, const Scenario& s,
                              const WorkLimits& limits, const std::string& prefix);

struct RenderDone {
  std::string error;   // "" once the file is in place; otherwise nothing was written
  long frames = 0;     // frames drawn
  bool still = false;  // a .png (one frame) rather than a video or a folder
  bool time_past_end = false;  // error: the time asked for is after the run's end
                               // (the message starts "time T: ...", for the caller's prefix)
};

// Called after each frame with (frames done, frames in all); or, while the runs are
// simulated ahead of drawing, with (thousandths of sim.duration simulated, 1000).
using RenderProgress = std::function<void(long done, long total)>;

// Simulates s (both modes with compare, the other one too with ghost) and draws it
// into request.out. The request must have passed check_render_request.
RenderDone render_to_file(const Scenario& s, const RenderRequest& request,
                          const RenderProgress& progress = {},
                          const RenderProgress& simulating = {});

}  // namespace sidestep::outputs
