#include "render_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "core/bounded_recording.h"
#include "frame_output.h"
#include "render/frame_target.h"
#include "render/offscreen/osmesa_context.h"
#include "render/opinion_plot.h"
#include "render/renderer.h"

namespace sidestep::outputs {

namespace {

constexpr int kMaxPixels = 8192;  // px, per side
constexpr double kMaxFps = 240.0;

struct Panel {
  Scenario scenario;
  std::string label, note;
};

// The header's second line: each flight time (or a summary of many), and the
// longest unbroken blocking spell of any aircraft (the `longest blocking` of run and
// crowds; an aircraft's total time blocking can be longer).
std::string flight_times(const Summary& s) {
  char buf[160];
  std::string out;
  const double blocking = s.longest_blocking;  // s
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
    std::snprintf(buf, sizeof buf, " \xC2\xB7 longest blocking %.1f s", blocking);
    out += buf;
  }
  return out;
}

// The aircraft whose arcs are drawn (and --zoom follows): the request's, by default
// aircraft 0 in a scenario of at most 4; -1: none.
int selected_aircraft(const RenderRequest& request, const Scenario& s) {
  return request.select.value_or(s.aircraft.size() <= 4 ? 0 : -1);
}

// The recording interval: every video frame (stills: every 0.02 s for the trails).
double record_interval(const Scenario& s, const RenderRequest& request, OutputKind kind) {
  return std::max(s.sim.dt, kind == OutputKind::mp4 ? request.speed / request.fps : 0.02);
}

// The panels and the ghost, and what their whole runs provide before the first
// frame is drawn (take_whole_runs).
struct Job {
  std::vector<Panel> panels;
  std::optional<Scenario> ghost;  // the other mode, drawn faintly behind (ghost)
  int width = 1280, height = 720;
  int selected = -1;
  std::optional<double> zoom;  // m, half-side of the square around the selected aircraft
  bool figure = false;
  double interval = 0.0;   // s between recorded frames
  render::Bounds bounds;   // the world of all runs, one camera for all panels
  double time_span = 0.0;  // s, the panels' longest run: the opinion plot's x axis
  double z_limit = 0.0;    // the opinion plot's y axis, over all panels
  double end = 0.0;        // s, the end of the longest run drawn, the ghost's too
};

// One run per panel, then the ghost's, each with its bounded recording.
std::vector<StreamedRun> start_runs(const Job& job, const HistoryLimits& limits) {
  std::vector<StreamedRun> runs;
  runs.reserve(job.panels.size() + 1);
  for (const Panel& p : job.panels) runs.emplace_back(p.scenario, job.interval, limits);
  if (job.ghost) runs.emplace_back(*job.ghost, job.interval, limits);
  return runs;
}

void advance_runs(std::vector<StreamedRun>& runs, double t) {
  for (StreamedRun& r : runs) r.advance_to(t);
}

// Simulates the runs to their end in slices of sim.duration / 1000, telling progress.
void advance_to_end(std::vector<StreamedRun>& runs, double duration, const RenderProgress& progress) {
  constexpr long kSlices = 1000;
  const auto all_done = [&] {
    return std::all_of(runs.begin(), runs.end(), [](const StreamedRun& r) { return r.done(); });
  };
  for (long k = 1; k < kSlices && !all_done(); ++k) {
    advance_runs(runs, duration * static_cast<double>(k) / kSlices);
    if (progress) progress(k, kSlices);
  }
  advance_runs(runs, kInf);
  if (progress) progress(kSlices, kSlices);
}

// The camera bounds, plot scales, end and flight times, from runs that are over.
void take_whole_runs(Job& job, std::vector<StreamedRun>& runs) {
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const RunExtent& e = runs[k].extent();
    const bool panel = k < job.panels.size();
    const render::Bounds b = render::run_bounds(panel ? job.panels[k].scenario : *job.ghost, e);
    job.bounds.add(b.min_x, b.min_y), job.bounds.add(b.max_x, b.max_y);
    job.end = std::max(job.end, e.end_time);
    if (!panel) continue;
    job.time_span = std::max(job.time_span, e.end_time);
    job.z_limit = std::max(job.z_limit, render::opinion_limit(e.largest_opinion));
    job.panels[k].note = flight_times(runs[k].finish());
  }
}

// The world a frame at time t shows: every run's extent, or with a zoom the square
// around the selected aircraft where the first panel's run has it at t.
render::Bounds world_shown(const Job& job, const std::vector<StreamedRun>& runs, double t) {
  if (!job.zoom || job.selected < 0) return job.bounds;
  const Recording& rec = runs.front().recording();
  if (rec.frames() == 0) return job.bounds;
  const std::size_t at = rec.at(rec.frame_at(t), static_cast<std::size_t>(job.selected));
  const double x = rec.x[at], y = rec.y[at], r = *job.zoom;
  render::Bounds b;
  b.add(x - r, y - r), b.add(x + r, y + r);
  return b;
}

// Draws all panels side by side at time t into the bound framebuffer; runs holds
// one recording per panel, then the ghost's.
void draw_frame(render::Renderer& r, const Job& job, const std::vector<StreamedRun>& runs, double t,
                float pixel_ratio) {
  r.begin_frame(job.width, job.height, pixel_ratio);
  const int count = static_cast<int>(job.panels.size());
  const int w = job.width / count;
  int divider_bottom = job.height;
  // One world scale and one plot scale for all panels, so they compare directly.
  if (job.figure) {
    for (int k = 0; k < count; ++k) {
      const Panel& p = job.panels[static_cast<std::size_t>(k)];
      render::FigureInput fig;
      fig.scenario = &p.scenario;
      fig.run = &runs[static_cast<std::size_t>(k)].recording();
      fig.title = p.label;
      fig.subtitle = p.note;
      fig.bounds = job.bounds;
      fig.time_span = job.time_span, fig.z_limit = job.z_limit;
      r.draw_figure(fig, {k * w, 0, w, job.height});
    }
  } else {
    render::DrawOptions options;
    options.selected = job.selected;
    options.plot_time_span = job.time_span, options.plot_z_limit = job.z_limit;
    // Side by side, one legend strip under all panels, unless their maps would keep less
    // than kLeastSceneShare of the frame with it; alone, the panel has its own (if it fits).
    options.legend = count == 1;
    int legend_h = count > 1 ? r.legend_height(job.width, options) : 0;
    if (legend_h > 0 && r.scene_viewport({0, 0, w, job.height - legend_h}, options).height * 100 <
                            job.height * render::kLeastSceneShare)
      legend_h = 0;
    const int panel_h = job.height - legend_h;
    const render::Viewport first{0, 0, w, panel_h};
    const render::Viewport scene = r.scene_viewport(first, options);
    const render::Camera cam = render::fit_camera(world_shown(job, runs, t), scene, render::fit_margin(scene));
    for (int k = 0; k < count; ++k) {
      const Panel& p = job.panels[static_cast<std::size_t>(k)];
      render::FrameInput in;
      in.scenario = &p.scenario;
      in.run = &runs[static_cast<std::size_t>(k)].recording();
      in.time = t;
      in.label = p.label, in.note = p.note;
      in.options = options;
      if (job.ghost) in.ghost = &runs.back().recording();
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

// The panels (and the ghost) of the request, not yet simulated.
Job make_job(const Scenario& s, const RenderRequest& request, OutputKind kind) {
  Job job;
  job.width = request.width, job.height = request.height;
  job.figure = request.figure;
  job.selected = selected_aircraft(request, s);
  job.zoom = request.zoom;
  job.interval = record_interval(s, request, kind);
  const auto add_panel = [&](bool opinion, const char* label) {
    Panel& p = job.panels.emplace_back();
    p.scenario = s;
    p.scenario.opinion.enabled = opinion;
    p.label = label;
  };
  if (request.compare) {
    add_panel(false, "filter only (blocking baseline)");
    add_panel(true, "with opinions");
  } else {
    add_panel(s.opinion.enabled, s.opinion.enabled ? "with opinions" : "filter only");
  }
  if (request.ghost) {
    job.ghost = s;
    job.ghost->opinion.enabled = !s.opinion.enabled;
    job.panels[0].label += job.ghost->opinion.enabled ? " (grey: with opinions)" : " (grey: filter only)";
  }
  return job;
}

// The runs drawn, simulated as far as the first frame needs: a still's are over (one
// pass, recording up to the moment shown); a video's start at t = 0, after a first
// pass that only gathers the whole runs' extents (see docs/rendering.md, "Streaming").
std::vector<StreamedRun> simulate(Job& job, const RenderRequest& request, OutputKind kind,
                                  const RenderProgress& simulating) {
  const std::size_t aircraft = job.panels[0].scenario.aircraft.size();
  const double duration = job.panels[0].scenario.sim.duration;
  HistoryLimits limits{history_frames(aircraft), job.figure, kInf};
  if (kind == OutputKind::png) {
    if (!job.figure) limits.keep_until = request.time.value_or(kInf);
    std::vector<StreamedRun> runs = start_runs(job, limits);
    advance_to_end(runs, duration, simulating);
    take_whole_runs(job, runs);
    return runs;
  }
  {
    std::vector<StreamedRun> first = start_runs(job, {3, false, -kInf});  // keeps no frame
    advance_to_end(first, duration, simulating);
    take_whole_runs(job, first);
  }
  return start_runs(job, limits);
}

// Draws the job's frames into output, simulating on as they need; "" or an error.
std::string draw_frames(const Job& job, std::vector<StreamedRun>& runs, const RenderRequest& request,
                        OutputKind kind, FrameOutput& output, const RenderProgress& progress,
                        long& frames) {
  std::string err;
  auto context = offscreen::OsmesaContext::create(job.width, job.height, err);
  if (!context) return err;
  const std::vector<unsigned char> font = render::read_default_font(err);
  if (!err.empty()) return err;
  auto renderer = render::Renderer::create(context->get_proc(), font, err);
  if (!renderer) return err;
  // Stills are supersampled 2x2; video frames are not (4x the fill on llvmpipe, and
  // the H.264 encoder smooths edges anyway), see docs/rendering.md.
  const int scale = request.supersample.value_or(kind == OutputKind::png) ? 2 : 1;
  render::FrameTarget target(renderer->gl(), job.width, job.height, scale);
  if (!target.error().empty()) return target.error();
  target.bind();

  render::Image image{job.width, job.height, {}};
  frames = kind == OutputKind::png
               ? 1
               : std::max(1L, std::lround((job.end / request.speed + request.hold) * request.fps));
  for (long k = 0; k < frames && err.empty(); ++k) {
    const double t = kind == OutputKind::png
                         ? request.time.value_or(job.end)
                         : std::min(job.end, static_cast<double>(k) / request.fps * request.speed);
    advance_runs(runs, t);
    draw_frame(*renderer, job, runs, t, target.scale());
    target.read_rgba(image.rgba);
    err = output.write(image);
    if (progress) progress(k + 1, frames);
  }
  return err.empty() ? output.finish() : err;
}

}  // namespace

std::string check_render_request(const RenderRequest& r, const Scenario& s,
                                 const std::string& prefix) {
  std::string err;
  const OutputKind kind = output_kind(r.out, err);
  if (!err.empty()) return err;
  const auto named = [&](const char* field) { return prefix + field; };
  for (const auto& [field, v] : {std::pair{"width", r.width}, {"height", r.height}})
    if (v < 1 || v > kMaxPixels)
      return named(field) + ": must be from 1 to " + std::to_string(kMaxPixels) + " pixels";
  if (!(r.fps >= 1e-3 && r.fps <= kMaxFps)) return named("fps") + ": must be from 0.001 to 240";
  if (!(r.speed >= 1e-6 && std::isfinite(r.speed)))
    return named("speed") + ": must be a finite number of at least 1e-6";
  if (!(r.hold >= 0.0 && std::isfinite(r.hold)))
    return named("hold") + ": must be a finite number of at least 0 s";
  if (r.time && !(*r.time >= 0.0 && std::isfinite(*r.time)))
    return named("time") + ": must be a finite number of at least 0 s";
  if (r.ghost && (r.compare || r.figure))
    return named("ghost") + " draws one panel; it takes neither " + named("compare") +
           " nor " + named("figure");
  if (r.figure && kind != OutputKind::png) return named("figure") + " writes a .png";
  if (r.time && kind != OutputKind::png)
    return named("time") + " picks the moment of a .png frame";
  if (kind == OutputKind::mp4 && (r.width % 2 != 0 || r.height % 2 != 0))
    return named("width") + " and " + named("height") +
           " must be even for an .mp4 (H.264, yuv420p)";
  if (r.select && (*r.select < -1 || *r.select >= static_cast<int>(s.aircraft.size())))
    return named("select") + ": the scenario has " + std::to_string(s.aircraft.size()) +
           " aircraft (0-based; -1: none)";
  if (r.zoom) {
    if (!(*r.zoom > 0.0 && std::isfinite(*r.zoom)))
      return named("zoom") + ": must be a finite number of metres above 0";
    if (r.figure) return named("zoom") + " follows an aircraft in frames; it does not take " + named("figure");
    if (selected_aircraft(r, s) < 0)
      return named("zoom") + " follows the selected aircraft: give " + named("select") + " N";
  }
  return "";
}

std::string render_over_limit(const RenderRequest& r, const Scenario& s, const WorkLimits& limits,
                              const std::string& prefix) {
  const double flights = (r.compare ? 2 : 1) + (r.ghost ? 1 : 0);
  if (const std::string e = flights_over_limit(s, flights, limits); !e.empty()) return e;
  std::string err;
  const bool still = output_kind(r.out, err) == OutputKind::png;
  const double frames = still ? 1.0 : std::ceil((s.sim.duration / r.speed + r.hold) * r.fps);
  const bool supersampled = r.supersample.value_or(still);
  const double pixels = frames * r.width * r.height * (supersampled ? 4.0 : 1.0);
  char detail[160];
  std::snprintf(detail, sizeof detail, "%.0f frames of %d x %d%s", frames, r.width, r.height,
                supersampled ? ", supersampled 2x2" : "");
  return over_limit(prefix + "out", pixels, limits.pixels, "pixels", detail, pixels / 10);
}

RenderDone render_to_file(const Scenario& s, const RenderRequest& request,
                          const RenderProgress& progress, const RenderProgress& simulating) {
  RenderDone done;
  const OutputKind kind = output_kind(request.out, done.error);
  if (!done.error.empty()) return done;
  done.still = kind == OutputKind::png;
  // Open the output first: a bad path fails before any work and leaves nothing.
  std::unique_ptr<FrameOutput> output =
      open_output(kind, request.out, request.width, request.height, request.fps, done.error);
  if (!output) return done;
  Job job = make_job(s, request, kind);
  std::vector<StreamedRun> runs = simulate(job, request, kind, simulating);
  if (const double end = job.end; request.time && *request.time > end) {
    char text[160];
    std::snprintf(text, sizeof text, "time %g: past the end of the run, which lasts %.2f s%s", *request.time,
                  end, job.panels.size() > 1 || job.ghost ? " (the longer of the runs drawn)" : "");
    done.error = text;
    done.time_past_end = true;
    return done;
  }
  done.error = draw_frames(job, runs, request, kind, *output, progress, done.frames);
  return done;
}

}  // namespace sidestep::outputs
