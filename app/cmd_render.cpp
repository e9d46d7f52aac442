// sidestep render SCENARIO --out FILE: frames, videos and figures, headless (OSMesa).
#include <chrono>
#include <csignal>
#include <cstdio>
#include <optional>

#include "commands.h"
#include "core/scenario_io.h"
#include "options.h"
#include "output_files.h"
#include "output_note.h"
#include "progress_bar.h"
#include "render/export/render_file.h"
#include "scenario_options.h"

namespace sidestep::app {

namespace {

constexpr const char* kHelp = R"(usage: sidestep render SCENARIO --out FILE [options]

Simulate the scenario and draw it headless (OSMesa, no display needed).
FILE ending in .mp4 is an H.264 video (needs the ffmpeg executable), .png one frame
(or the figure with --figure), and a folder (a name without extension, or ending
in /) gets numbered PNG frames frame_00000.png, ...

options:
  --out FILE               the output (required)
  --width N --height N     image size in pixels (default 1280 x 720)
  --fps F                  video frames per second (default 30)
  --speed S                simulated seconds per video second (default 1)
  --time T                 for .png: the moment drawn, s, from 0 to the run's end
                           (default: the end; later is an error that says the length)
  --hold S                 seconds the last frame is held in a video (default 1)
  --compare                filter only (left) and with opinions (right), labelled,
                           with the flight times
  --ghost                  draw the other mode's run (filter only, or with
                           opinions under --no-opinion) faintly behind this one
  --figure                 the paper-style figure (trajectories, opinions below);
                           with --compare the two runs side by side
  --zoom R                 show the square of half-side R (m) around the selected
                           aircraft, following it (with --select N in a crowd)
  --select N               draw the filter arcs of aircraft N (default 0 when the
                           scenario has at most 4 aircraft; -1: none)
  --no-opinion, --seed N, --set SECTION.KEY=VALUE   as for `sidestep run`
  --supersample            2x2 supersampled frames (default for .png; video
                           rendering is then about 4x slower)
  --no-supersample         no supersampling (default for video and folders)
  --max-work N             accept up to N aircraft-steps and 10 N pixels (frames
                           x width x height; default 1e10, docs/reliability.md)
  --quiet                  no text on stdout, no progress bar, no "wrote" line
  --progress-lines         one line "progress DONE/TOTAL" per video frame on stderr,
                           also when it is not a terminal (the editor's export reads them)
  --help                   this text

The progress bar shows on stderr when it is a terminal; the file written is named on
stderr as "sidestep render: wrote FILE ...".
exit codes: 0 success, 2 bad usage or input (nothing is written then).
)";

}  // namespace

int render_command(const Args& args) {
  try {
    const Options opt = with_scenario_options(
        args, {"--compare", "--figure", "--ghost", "--quiet", "--help", "--supersample",
               "--no-supersample", "--progress-lines"},
        {"--out", "--width", "--height", "--fps", "--speed", "--time", "--hold", "--select",
         "--zoom", "--max-work"});
    if (opt.has("--help")) {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (opt.positionals().size() != 1)
      throw UsageError{"expected one scenario file (sidestep render --help)"};
    const auto out_path = opt.value("--out");
    if (!out_path) throw UsageError{"--out FILE is required (.mp4, .png or a folder)"};
    if (opt.has("--compare") && opt.has("--no-opinion"))
      throw UsageError{"--compare draws both modes; it does not take --no-opinion"};
    check_output_paths({{"--out", *out_path, true}});
    outputs::RenderRequest request;
    request.out = *out_path;
    request.width = static_cast<int>(opt.integer("--width", 1).value_or(request.width));
    request.height = static_cast<int>(opt.integer("--height", 1).value_or(request.height));
    request.fps = opt.number("--fps", 1e-3).value_or(request.fps);
    request.speed = opt.number("--speed", 1e-6).value_or(request.speed);
    request.hold = opt.number("--hold", 0.0).value_or(request.hold);
    request.time = opt.number("--time", 0.0);
    if (const auto select = opt.integer("--select", -1)) request.select = static_cast<int>(*select);
    if (opt.has("--zoom")) request.zoom = opt.number("--zoom", 0.0);
    request.compare = opt.has("--compare");
    request.ghost = opt.has("--ghost");
    request.figure = opt.has("--figure");
    if (opt.has("--supersample")) request.supersample = true;
    else if (opt.has("--no-supersample")) request.supersample = false;

    const WorkLimits limits = work_limits(max_work(opt));
    const ScenarioLoad load = load_scenario_file(opt.positionals()[0], scenario_overrides(opt), {},
                                                 limits.aircraft_steps);
    if (!load.ok()) {
      std::fprintf(stderr, "sidestep render: %s\n", load.error.c_str());
      return 2;
    }
    if (const std::string err = outputs::check_render_request(request, load.scenario, "--");
        !err.empty())
      throw UsageError{err};
    if (const std::string e = outputs::render_over_limit(request, load.scenario, limits, "--");
        !e.empty())
      throw UsageError{e};
    std::signal(SIGPIPE, SIG_IGN);  // a dying ffmpeg is an error message, not a kill

    const auto t0 = std::chrono::steady_clock::now();
    const bool quiet = opt.has("--quiet");
    const ProgressStyle style = progress_style(quiet, opt.has("--progress-lines"));
    std::optional<ProgressBar> bar, simulating;
    const outputs::RenderDone done = outputs::render_to_file(
        load.scenario, request,
        [&](long k, long total) {
          simulating.reset();
          if (total > 1 && !bar) bar.emplace("rendering", total, style);
          if (bar) bar->update(k);
        },
        [&](long k, long total) {  // a bar on a terminal, never --progress-lines (frames only)
          if (!simulating) simulating.emplace("simulating", total, progress_style(quiet));
          simulating->update(k);
        });
    simulating.reset();
    bar.reset();
    if (!done.error.empty()) {
      // The run's length is known once it is simulated: a --time past it is bad usage.
      std::fprintf(stderr, "sidestep render: %s%s\n", done.time_past_end ? "--" : "", done.error.c_str());
      return 2;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    char what[160];
    if (done.still)
      std::snprintf(what, sizeof what, "%dx%d", request.width, request.height);
    else
      std::snprintf(what, sizeof what, "%ld frames, %dx%d, %.3g fps, %.2f s of video, in %.1f s", done.frames,
                    request.width, request.height, request.fps, static_cast<double>(done.frames) / request.fps,
                    wall);
    note_written("render", *out_path, what, quiet);
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sidestep render: %s\n", e.message.c_str());
    return 2;
  }
}

}  // namespace sidestep::app
