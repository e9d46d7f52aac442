// The paper-style figure (its Figs. 5 and 6): the whole trajectories coloured by
// mode, start circles and target squares, grey dashed lines joining the pair while
// their opinions are active, opinion-guided heading arrows, and z over time below.
#include <algorithm>
#include <cmath>

#include "legend.h"
#include "opinion_plot.h"
#include "painters.h"

namespace sidestep::render {

namespace {

constexpr double kPairLineEvery = 1.0;  // s between dashed pair lines

void paint_pair_lines_over_time(DrawList& out, const Recording& rec, const Viewport& vp,
                                const Camera& cam) {
  double next = 0.0;
  for (std::size_t f = 0; f + 1 < rec.frames(); ++f) {
    if (rec.time[f] + 1e-9 < next) continue;
    if (paint_pair_lines(out, rec, f, vp, cam, {1.2f, 5.0f, 4.0f, 170}))
      next = rec.time[f] + kPairLineEvery;
  }
}

// Arrows of the opinion-guided heading at evenly spaced times while it differs from
// the desired heading (the opinions steer), else along the path.
void paint_nominal_arrows(DrawList& out, const Recording& rec, const Viewport& vp,
                          const Camera& cam, int arrows) {
  if (arrows <= 0 || rec.frames() < 2) return;
  for (std::size_t i = 0; i < rec.aircraft; ++i) {
    std::vector<std::size_t> steering;
    for (std::size_t f = 0; f < rec.frames(); ++f) {
      const std::size_t a = rec.at(f, i);
      if (rec.mode[a] != Mode::arrived && std::abs(rec.nominal[a] - rec.desired[a]) > 0.02f)
        steering.push_back(f);
    }
    for (int k = 0; k < arrows && !steering.empty(); ++k) {
      const std::size_t f = steering[steering.size() * (2 * static_cast<std::size_t>(k) + 1) /
                                     (2 * static_cast<std::size_t>(arrows))];
      const std::size_t a = rec.at(f, i);
      out.arrow(to_pixel(cam, vp, rec.x[a], rec.y[a]), rec.nominal[a], 22.0f, 2.0f,
                palette::nominal);
    }
  }
}

}  // namespace

void paint_figure(DrawList& out, const FigureInput& in, const Viewport& vp) {
  if (!in.scenario || !in.run || in.run->frames() == 0) return;
  const Scenario& s = *in.scenario;
  const Recording& rec = *in.run;
  const int title_h = in.title.empty() ? 8 : in.subtitle.empty() ? 34 : 52;
  const int plot_h = std::clamp(vp.height * 30 / 100, 80, 320);
  LegendItems items;
  items.headings = false, items.safety_radius = false;
  items.nominal_arrow = in.arrows > 0;
  const int legend_h = in.legend ? static_cast<int>(std::ceil(legend_height(out.font(), static_cast<float>(vp.width), items))) : 0;
  Viewport scene{vp.x, vp.y + title_h, vp.width, vp.height - title_h - plot_h - legend_h};
  const Camera cam = in.bounds.empty
                         ? fit_run(s, &rec, scene)
                         : fit_camera(in.bounds, scene, fit_margin(scene));
  const float cx = static_cast<float>(vp.x + vp.width / 2);
  if (!in.title.empty()) out.text({cx, static_cast<float>(vp.y + 24)}, in.title, 18, palette::ink, Align::center);
  if (!in.subtitle.empty())
    out.text({cx, static_cast<float>(vp.y + 44)}, in.subtitle, 14, palette::muted, Align::center);

  FrameInput frame;
  frame.scenario = &s;
  frame.run = &rec;
  frame.time = rec.end_time();
  frame.options.header = false;
  frame.options.opinion_plot = false;
  frame.options.legend = false;
  frame.options.headings = false;
  frame.options.safety_radius = false;
  frame.options.pair_lines = false;
  frame.options.aircraft = false;
  paint_pair_lines_over_time(out, rec, scene, cam);
  paint_frame(out, frame, scene, cam);
  paint_nominal_arrows(out, rec, scene, cam, in.arrows);

  if (in.legend)
    paint_legend(out, {static_cast<float>(vp.x), static_cast<float>(scene.y + scene.height)},
                 static_cast<float>(vp.width), items);

  OpinionPlot plot;
  plot.min = {static_cast<float>(vp.x + 8), static_cast<float>(vp.y + vp.height - plot_h + 4)};
  plot.max = {static_cast<float>(vp.x + vp.width - 8), static_cast<float>(vp.y + vp.height - 4)};
  plot.upto_frame = rec.frames() - 1;
  plot.time_marker = false;
  plot.time_span = in.time_span;
  plot.z_limit = in.z_limit;
  paint_opinion_plot(out, s, rec, plot);
}

}  // namespace sidestep::render
