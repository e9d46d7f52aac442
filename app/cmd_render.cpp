// sidestep render SCENARIO --out FILE: frames, videos and figures, headless (OSMesa).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <optional>

#include "commands.h"
#include "core/recording.h"
#include "core/scenario_io.h"
#include "frame_output.h"
#include "render/offscreen/osmesa_context.h"
#include "options.h"
#include "output_files.h"
#include "progress_bar.h"
#include "render/frame_target.h"
#include "render/opinion_plot.h"
#include "render/renderer.h"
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
  --time T                 for .png: the moment drawn, s (default: the end)
  --hold S                 seconds the last frame is held in a video (default 1)
  --compare                filter only (left) and with opinions (right), labelled,
                           with the flight times
  --ghost                  draw the other mode's run (filter only, or with
                           opinions under --no-opinion) faintly behind this one
  --figure                 the paper-style figure (trajectories, opinions below);
                           with --compare the two runs side by side
  --select N               draw the filter arcs of aircraft N (default 0 when the
                           scenario has at most 4 aircraft; -1: none)
  --no-opinion, --seed N, --set SECTION.KEY=VALUE   as for `sidestep run`
  --supersample            2x2 supersampled frames (default for .png; video
                           rendering is then about 4x slower)
  --no-supersample         no supersampling (default for video and folders)
  --max-work N             accept up to N aircraft-steps and 10 N pixels (frames
                           x width x height; default 1e10, docs/reliability.md)
  --quiet                  no text on stdout
  --help                   this text

exit codes: 0 success, 2 bad usage or input (nothing is written then).
)";

struct Panel {
  Scenario scenario;
  RecordedRun run;
  std::string label, note;
};

// The header's second line: each flight time (or a summary of many), and the
// longest time an aircraft spent blocking.
std::string flight_times(const Summary& s) {
  char buf[160];
  std::string out;
  double blocking = 0.0;
  for (const AircraftSummary& a : s.aircraft) blocking = std::max(blocking, a.time_blocking);
  if (s.aircraft.size() <= 4) {
    for (const AircraftSummary& a : s.aircraft) {
      const char* sep = out.empty() ? "flight time" : " \xC2\xB7";
      if (a.flight_time)
        std::snprintf(buf, sizeof buf, "%s %s %.1f s", sep, a.name.c_str(), *a.flight_time);
      else
        std::snprintf(buf, sizeof buf, "%s %s did not arrive", sep, a.name.c_str());
      out += buf;
    }
  } else {
    std::size_t arrived = 0;
    double total = 0.0, longest = 0.0;
    for (const AircraftSummary& a : s.aircraft)
      if (a.flight_time) ++arrived, total += *a.flight_time, longest = std::max(longest, *a.flight_time);
    std::snprintf(buf, sizeof buf, "arrived %zu of %zu", arrived, s.aircraft.size());
    out = buf;
    if (arrived > 0) {
      std::snprintf(buf, sizeof buf, " \xC2\xB7 flight time mean %.1f s, longest %.1f s",
                    total / static_cast<double>(arrived), longest);
      out += buf;
    }
  }
  if (blocking >= 0.05) {
    std::snprintf(buf, sizeof buf, " \xC2\xB7 blocking up to %.1f s", blocking);
    out += buf;
  }
  return out;
}

// The recording interval: every video frame, but at most ~20 M aircraft-frames kept.
double record_interval(const Scenario& s, double wanted) {
  const double steps = s.sim.duration / s.sim.dt;
  const double budget = 2.0e7 / std::max<double>(1.0, static_cast<double>(s.aircraft.size()));
  return std::max({wanted, s.sim.dt, s.sim.duration / std::max(1.0, std::min(steps, budget))});
}

struct Job {
  std::vector<Panel> panels;
  std::optional<RecordedRun> ghost;  // the other mode, drawn faintly behind (--ghost)
  int width = 1280, height = 720;
  int selected = -1;
  bool figure = false;
};

// Draws all panels side by side at time t into the bound framebuffer.
void draw_frame(render::Renderer& r, const Job& job, double t, float pixel_ratio) {
  r.begin_frame(job.width, job.height, pixel_ratio);
  const int count = static_cast<int>(job.panels.size());
  const int w = job.width / count;
  int divider_bottom = job.height;
  // One world scale and one plot scale for all panels, so they compare directly.
  render::Bounds bounds;
  double span = 0.0, zl = 0.0;
  for (const Panel& p : job.panels) {
    const render::Bounds b = render::run_bounds(p.scenario, &p.run.recording);
    bounds.add(b.min_x, b.min_y), bounds.add(b.max_x, b.max_y);
    span = std::max(span, p.run.recording.end_time());
    zl = std::max(zl, render::opinion_limit(p.run.recording));
  }
  if (job.figure) {
    for (int k = 0; k < count; ++k) {
      const Panel& p = job.panels[static_cast<std::size_t>(k)];
      render::FigureInput fig;
      fig.scenario = &p.scenario;
      fig.run = &p.run.recording;
      fig.title = p.label;
      fig.subtitle = p.note;
      fig.bounds = bounds;
      fig.time_span = span, fig.z_limit = zl;
      r.draw_figure(fig, {k * w, 0, w, job.height});
    }
  } else {
    render::DrawOptions options;
    options.selected = job.selected;
    options.plot_time_span = span, options.plot_z_limit = zl;
    // Side by side, one legend strip under all panels; alone, the panel has its own.
    const int legend_h = count > 1 ? r.legend_height(job.width, options) : 0;
    const int panel_h = job.height - legend_h;
    options.legend = count == 1;
    const render::Viewport first{0, 0, w, panel_h};
    const render::Viewport scene = r.scene_viewport(first, options);
    if (job.ghost) {
      const render::Bounds b = render::run_bounds(job.panels[0].scenario, &job.ghost->recording);
      bounds.add(b.min_x, b.min_y), bounds.add(b.max_x, b.max_y);
    }
    const render::Camera cam = render::fit_camera(bounds, scene, render::fit_margin(scene));
    for (int k = 0; k < count; ++k) {
      const Panel& p = job.panels[static_cast<std::size_t>(k)];
      render::FrameInput in;
      in.scenario = &p.scenario;
      in.run = &p.run.recording;
      in.time = t;
      in.label = p.label, in.note = p.note;
      in.options = options;
      if (job.ghost) in.ghost = &job.ghost->recording;
      // The camera is relative to each panel's scene, so one camera is one world scale.
      r.draw(in, {k * w, 0, w, panel_h}, cam);
    }
    if (legend_h > 0) r.draw_legend({0, panel_h, job.width, legend_h}, options);
    divider_bottom = panel_h;
  }
  if (count > 1) {
    render::DrawList& d = r.scratch();
    d.clear();
    for (int k = 1; k < count; ++k)
      d.line({static_cast<float>(k * w), 0}, {static_cast<float>(k * w), static_cast<float>(divider_bottom)},
             2.0f, render::palette::grid);
    r.submit(d);
    d.clear();
  }
}

}  // namespace

int render_command(const Args& args) {
  try {
    std::vector<std::string> flags = {"--compare", "--figure", "--ghost", "--quiet", "--help",
                                      "--supersample", "--no-supersample"};
    std::vector<std::string> valued = {"--out", "--width", "--height", "--fps", "--speed",
                                       "--time", "--hold", "--select", "--max-work"};
    flags.insert(flags.end(), kScenarioFlags.begin(), kScenarioFlags.end());
    valued.insert(valued.end(), kScenarioValued.begin(), kScenarioValued.end());
    const Options opt(args, flags, valued, kScenarioRepeatable);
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
    Job job;
    job.width = static_cast<int>(opt.integer("--width", 1).value_or(1280));
    job.height = static_cast<int>(opt.integer("--height", 1).value_or(720));
    if (job.width > 8192 || job.height > 8192) throw UsageError{"--width/--height: at most 8192"};
    const double fps = opt.number("--fps", 1e-3).value_or(30.0);
    const double speed = opt.number("--speed", 1e-6).value_or(1.0);
    const double hold = opt.number("--hold", 0.0).value_or(1.0);
    if (fps > 240) throw UsageError{"--fps: at most 240"};
    job.figure = opt.has("--figure");
    check_output_paths({{"--out", *out_path, true}});
    std::string err;
    const OutputKind kind = output_kind(*out_path, err);
    if (!err.empty()) throw UsageError{err};
    if (opt.has("--ghost") && (opt.has("--compare") || opt.has("--figure")))
      throw UsageError{"--ghost draws one panel; it takes neither --compare nor --figure"};
    if (job.figure && kind != OutputKind::png) throw UsageError{"--figure writes a .png"};
    if (opt.has("--time") && kind != OutputKind::png)
      throw UsageError{"--time picks the moment of a .png frame"};

    const WorkLimits limits = work_limits(max_work(opt));
    const ScenarioLoad load = load_scenario_file(opt.positionals()[0], scenario_overrides(opt), {},
                                                 limits.aircraft_steps);
    if (!load.ok()) {
      std::fprintf(stderr, "sidestep render: %s\n", load.error.c_str());
      return 2;
    }
    const double flights = (opt.has("--compare") ? 2 : 1) + (opt.has("--ghost") ? 1 : 0);
    if (const std::string e = flights_over_limit(load.scenario, flights, limits); !e.empty())
      throw UsageError{e};
    {  // frames x pixels, the frames bounded by sim.duration
      const bool still = kind == OutputKind::png;
      const double frames = still ? 1.0 : std::ceil((load.scenario.sim.duration / speed + hold) * fps);
      const bool supersampled = opt.has("--supersample") || (still && !opt.has("--no-supersample"));
      const double pixels = frames * job.width * job.height * (supersampled ? 4.0 : 1.0);
      char detail[160];
      std::snprintf(detail, sizeof detail, "%.0f frames of %d x %d%s", frames, job.width, job.height,
                    supersampled ? ", supersampled 2x2" : "");
      if (const std::string e = over_limit("--out", pixels, limits.pixels, "pixels", detail, pixels / 10);
          !e.empty())
        throw UsageError{e};
    }
    const long long select_default = load.scenario.aircraft.size() <= 4 ? 0 : -1;
    job.selected = static_cast<int>(opt.integer("--select", -1).value_or(select_default));
    if (job.selected >= static_cast<int>(load.scenario.aircraft.size()))
      throw UsageError{"--select: the scenario has " + std::to_string(load.scenario.aircraft.size()) +
                       " aircraft (0-based)"};

    // Open the output first: a bad path fails before any work and leaves nothing.
    std::unique_ptr<FrameOutput> output = open_output(kind, *out_path, job.width, job.height, fps, err);
    if (!output) {
      std::fprintf(stderr, "sidestep render: %s\n", err.c_str());
      return 2;
    }
    std::signal(SIGPIPE, SIG_IGN);  // a dying ffmpeg is an error message, not a kill

    const auto t0 = std::chrono::steady_clock::now();
    const double interval = record_interval(load.scenario, kind == OutputKind::mp4 ? speed / fps : 0.02);
    const auto add_panel = [&](bool opinion, const char* label) {
      Panel& p = job.panels.emplace_back();
      p.scenario = load.scenario;
      p.scenario.opinion.enabled = opinion;
      p.label = label;
    };
    if (opt.has("--compare")) {
      add_panel(false, "filter only (blocking baseline)");
      add_panel(true, "with opinions");
    } else {
      add_panel(load.scenario.opinion.enabled,
                load.scenario.opinion.enabled ? "with opinions" : "filter only");
    }
    if (opt.has("--ghost")) {
      Scenario other = load.scenario;
      other.opinion.enabled = !other.opinion.enabled;
      job.ghost = record_run(other, interval);
      job.panels[0].label += other.opinion.enabled ? " (grey: with opinions)" : " (grey: filter only)";
    }
    for (Panel& p : job.panels) {
      p.run = record_run(p.scenario, interval);
      p.note = flight_times(p.run.summary);
    }

    auto context = offscreen::OsmesaContext::create(job.width, job.height, err);
    if (!context) {
      std::fprintf(stderr, "sidestep render: %s\n", err.c_str());
      return 2;
    }
    const std::vector<unsigned char> font = render::read_default_font(err);
    if (!err.empty()) {
      std::fprintf(stderr, "sidestep render: %s\n", err.c_str());
      return 2;
    }
    auto renderer = render::Renderer::create(context->get_proc(), font, err);
    if (!renderer) {
      std::fprintf(stderr, "sidestep render: %s\n", err.c_str());
      return 2;
    }
    // Stills are supersampled 2x2; video frames are not (4x the fill on llvmpipe, and
    // the H.264 encoder smooths edges anyway), see docs/rendering.md.
    const int scale = opt.has("--supersample") ? 2 : opt.has("--no-supersample") ? 1
                      : kind == OutputKind::png ? 2 : 1;
    render::FrameTarget target(renderer->gl(), job.width, job.height, scale);
    if (!target.error().empty()) {
      std::fprintf(stderr, "sidestep render: %s\n", target.error().c_str());
      return 2;
    }
    target.bind();

    double end = job.ghost ? job.ghost->recording.end_time() : 0.0;
    for (const Panel& p : job.panels) end = std::max(end, p.run.recording.end_time());
    render::Image image{job.width, job.height, {}};
    long frames = 1;
    if (kind == OutputKind::png) {
      draw_frame(*renderer, job, opt.number("--time", 0.0).value_or(end), target.scale());
      target.read_rgba(image.rgba);
      err = output->write(image);
    } else {
      frames = std::max(1L, std::lround((end / speed + hold) * fps));
      ProgressBar bar("rendering", frames);
      for (long k = 0; k < frames && err.empty(); ++k) {
        draw_frame(*renderer, job, std::min(end, static_cast<double>(k) / fps * speed), target.scale());
        target.read_rgba(image.rgba);
        err = output->write(image);
        bar.update(k + 1);
      }
    }
    if (err.empty()) err = output->finish();
    if (!err.empty()) {
      std::fprintf(stderr, "sidestep render: %s\n", err.c_str());
      return 2;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!opt.has("--quiet")) {
      if (kind == OutputKind::png)
        std::printf("wrote %s (%dx%d)\n", out_path->c_str(), job.width, job.height);
      else
        std::printf("wrote %s: %ld frames, %dx%d, %.3g fps, %.2f s of video, in %.1f s\n",
                    out_path->c_str(), frames, job.width, job.height, fps,
                    static_cast<double>(frames) / fps, wall);
    }
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sidestep render: %s\n", e.message.c_str());
    return 2;
  }
}

}  // namespace sidestep::app
