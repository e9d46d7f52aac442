// One frame of a run: grid, markers, trails, safety radii, pair lines, the selected
// aircraft's filter arcs, heading arrows, glyphs, labels, legend, header and plot.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/angles.h"
#include "legend.h"
#include "opinion_plot.h"
#include "painters.h"

namespace sidestep::render {

namespace {

constexpr int kHeaderHeight = 48;       // px
constexpr std::size_t kTrailBudget = 150000;  // segments per frame over all aircraft
constexpr std::size_t kFewAircraft = 30;      // labels, arrows and radii up to this many
constexpr std::size_t kCrowd = 2000;          // beyond: plain 5 px glyphs, no markers

int plot_height(const Viewport& vp) { return std::clamp(vp.height * 22 / 100, 90, 200); }

// Pixel size of an aircraft glyph: the safety radius on screen, kept readable.
float glyph_size(const Scenario& s, const Camera& cam) {
  const float from_radius = static_cast<float>(s.model.radius * cam.pixels_per_metre * 0.9);
  const float least = s.aircraft.size() > kCrowd ? 5.0f : 8.0f;
  return std::clamp(from_radius, least, 22.0f);
}

void paint_grid(DrawList& out, const Viewport& vp, const Camera& cam) {
  const double step = nice_step(std::max(vp.width, vp.height) / cam.pixels_per_metre, 10);
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  to_world(cam, vp, {static_cast<float>(vp.x), static_cast<float>(vp.y + vp.height)}, x0, y0);
  to_world(cam, vp, {static_cast<float>(vp.x + vp.width), static_cast<float>(vp.y)}, x1, y1);
  const float top = static_cast<float>(vp.y), bottom = static_cast<float>(vp.y + vp.height);
  const float left = static_cast<float>(vp.x), right = static_cast<float>(vp.x + vp.width);
  for (double x = std::ceil(x0 / step) * step; x <= x1; x += step) {
    const float px = to_pixel(cam, vp, x, 0).x;
    out.line({px, top}, {px, bottom}, 1.0f, palette::grid);
  }
  for (double y = std::ceil(y0 / step) * step; y <= y1; y += step) {
    const float py = to_pixel(cam, vp, 0, y).y;
    out.line({left, py}, {right, py}, 1.0f, palette::grid);
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "grid %g m", step);
  out.text({right - 8, bottom - 8}, buf, 12, palette::muted, Align::right);
}

void paint_markers(DrawList& out, const Scenario& s, const Viewport& vp, const Camera& cam) {
  const std::size_t n = s.aircraft.size();
  const bool few = n <= kFewAircraft;
  const float size = few ? 6.0f : 3.0f;
  // Hundreds of 1 px outlines: the fringe would be two thirds of a crowd map's vertices.
  const bool aa = out.antialias();
  out.set_antialias(aa && few);
  for (std::size_t i = 0; i < n; ++i) {
    const Rgba c = few ? series_colour(i) : with_alpha(palette::muted, 150);
    const AircraftDef& a = s.aircraft[i];
    const Point p0 = to_pixel(cam, vp, a.start[0], a.start[1]);
    const Point p1 = to_pixel(cam, vp, a.target[0], a.target[1]);
    if (few) out.circle(p0, size, 2.0f, c);
    out.rect_outline({p1.x - size, p1.y - size}, {p1.x + size, p1.y + size}, few ? 2.0f : 1.0f, c);
  }
  out.set_antialias(aa);
}

// The path flown up to `frame`, each segment in the colour of its mode.
void paint_trails(DrawList& out, const Recording& rec, std::size_t frame, const Viewport& vp,
                  const Camera& cam, std::uint8_t alpha, bool grey, float width) {
  const std::size_t n = rec.aircraft;
  if (n == 0 || frame == 0) return;
  const std::size_t stride = std::max<std::size_t>(1, frame * n / kTrailBudget + 1);
  for (std::size_t i = 0; i < n; ++i) {
    Point prev = to_pixel(cam, vp, rec.x[rec.at(0, i)], rec.y[rec.at(0, i)]);
    for (std::size_t k = std::min(stride, frame);; k = std::min(k + stride, frame)) {
      const std::size_t a = rec.at(k, i);
      const Point p = to_pixel(cam, vp, rec.x[a], rec.y[a]);
      const Mode m = rec.mode[rec.at(k - std::min(k, stride), i)];
      if (m != Mode::arrived || k == std::min(stride, frame))
        out.line(prev, p, width, with_alpha(grey ? palette::ghost : mode_colour(m), alpha));
      prev = p;
      if (k == frame) break;
    }
  }
}


// The paper's filter figure around one aircraft: the safe headings in green, each
// unsafe arc split at the bearing into the half the filter leaves to the left
// (counter-clockwise, yellow) and the half it leaves to the right (red).
void paint_filter_arcs(DrawList& out, const Recording& rec, std::size_t frame, int selected,
                       Point c, float glyph) {
  const float r0 = glyph + 7.0f, r1 = r0 + 5.0f;
  out.annular_sector(c, r0, r1, 0.0f, 6.2831853f, with_alpha(palette::safe_arc, 170));
  for (int q = rec.pair_begin[frame]; q < rec.pair_begin[frame + 1]; ++q) {
    const RecordedPair& p = rec.pairs[static_cast<std::size_t>(q)];
    if (p.i != selected && p.j != selected) continue;
    const UnsafeArc& arc = p.i == selected ? p.arc_i : p.arc_j;
    if (arc.half_width <= 0.0) continue;
    const float b = static_cast<float>(arc.bearing), w = static_cast<float>(arc.half_width);
    out.annular_sector(c, r0 - 0.5f, r1 + 0.5f, b, b + w, with_alpha(palette::unsafe_plus, 220));
    out.annular_sector(c, r0 - 0.5f, r1 + 0.5f, b - w, b, with_alpha(palette::unsafe_minus, 220));
  }
}

void paint_headings(DrawList& out, const Recording& rec, std::size_t frame, std::size_t i,
                    Point c, float glyph) {
  const std::size_t a = rec.at(frame, i);
  if (rec.mode[a] == Mode::arrived) return;
  const float len = 2.2f * glyph + 8.0f;
  const double desired = rec.desired[a], nominal = rec.nominal[a], safe = rec.safe[a];
  constexpr double kSame = 0.02;  // rad: arrows closer than this would overlap
  out.arrow(c, desired, len, 1.5f, palette::desired, true);
  if (std::abs(wrap(nominal - desired)) > kSame)
    out.arrow(c, nominal, len, 2.0f, palette::nominal);
  if (std::abs(wrap(safe - nominal)) > kSame) out.arrow(c, safe, len, 2.0f, palette::safe);
}

void paint_glyphs(DrawList& out, const Recording& rec, std::size_t frame, const Viewport& vp,
                  const Camera& cam, float glyph, bool ghost) {
  const bool crowd = rec.aircraft > kCrowd;  // outlines and fringes would be most of the cost
  const Rgba outline = ghost || crowd ? with_alpha(palette::background, 0) : palette::background;
  const bool aa = out.antialias();
  out.set_antialias(aa && !crowd);
  for (std::size_t i = 0; i < rec.aircraft; ++i) {
    const std::size_t a = rec.at(frame, i);
    const Point p = to_pixel(cam, vp, rec.x[a], rec.y[a]);
    const Rgba fill = ghost ? with_alpha(palette::ghost, 140) : mode_colour(rec.mode[a]);
    out.aircraft(p, rec.heading[a], glyph, fill, outline);
  }
  out.set_antialias(aa);
}

// The label and the note are cut to fit beside the clock and within the panel.
void paint_header(DrawList& out, const FrameInput& in, const Viewport& vp, double time) {
  const float x0 = static_cast<float>(vp.x + 12), x1 = static_cast<float>(vp.x + vp.width - 12);
  const float y = static_cast<float>(vp.y);
  char clock[32];
  std::snprintf(clock, sizeof clock, "t = %.1f s", time);
  const float clock_w = text_width(out.font(), clock, 18), gap = 12.0f;  // px
  if (!in.label.empty())
    out.text({x0, y + 22}, fit_text(out.font(), in.label, 18, x1 - x0 - clock_w - gap), 18, palette::ink);
  if (!in.note.empty()) out.text({x0, y + 41}, fit_text(out.font(), in.note, 14, x1 - x0), 14, palette::muted);
  out.text({x1, y + 22}, clock, 18, palette::ink, Align::right);
}

}  // namespace

LegendItems legend_items(const DrawOptions& o) {
  LegendItems items;
  items.markers = o.markers;
  items.safety_radius = o.safety_radius;
  items.pair_line = o.pair_lines;
  items.headings = o.headings;
  items.arcs = o.selected >= 0;
  return items;
}

int legend_strip_height(const Viewport& vp, const DrawOptions& o, const FontAtlas& font) {
  LegendItems items = legend_items(o);
  items.ghost = true;  // room for it whether or not a ghost is drawn
  return static_cast<int>(std::ceil(legend_height(font, static_cast<float>(vp.width), items)));
}

// The scene's part of vp with exactly these decorations (its height may be 0 or less).
static Viewport scene_within(const Viewport& vp, const DrawOptions& o, const FontAtlas& font) {
  Viewport v = vp;
  if (o.header) v.y += kHeaderHeight, v.height -= kHeaderHeight;
  if (o.opinion_plot) v.height -= plot_height(vp);
  if (o.legend) v.height -= legend_strip_height(vp, o, font);
  return v;
}

DrawOptions fit_decorations(const Viewport& vp, const DrawOptions& options, const FontAtlas& font) {
  DrawOptions o = options;
  const auto cramped = [&] { return scene_within(vp, o, font).height * 100 < vp.height * kLeastSceneShare; };
  if (cramped()) o.legend = false;
  if (cramped()) o.opinion_plot = false;
  if (cramped()) o.header = false;
  return o;
}

Viewport scene_viewport(const Viewport& vp, const DrawOptions& o, const FontAtlas& font) {
  Viewport v = scene_within(vp, fit_decorations(vp, o, font), font);
  v.width = std::max(v.width, 1), v.height = std::max(v.height, 1);
  return v;
}

static Bounds marker_bounds(const Scenario& s) {
  Bounds b;
  for (const AircraftDef& a : s.aircraft) b.add(a.start[0], a.start[1]), b.add(a.target[0], a.target[1]);
  return b;
}

Bounds run_bounds(const Scenario& s, const RunExtent& extent) {
  Bounds b = marker_bounds(s);
  if (!extent.empty) b.add(extent.min_x, extent.min_y), b.add(extent.max_x, extent.max_y);
  return b;
}

Bounds run_bounds(const Scenario& s, const Recording* run) {
  Bounds b = marker_bounds(s);
  if (run)
    for (std::size_t k = 0; k < run->x.size(); ++k) b.add(run->x[k], run->y[k]);
  return b;
}

Camera fit_run(const Scenario& s, const Recording* run, const Viewport& scene_vp) {
  return fit_camera(run_bounds(s, run), scene_vp, fit_margin(scene_vp));
}

namespace {

// The background over vp outside the scene, where the decorations go.
void mask_outside(DrawList& out, const Viewport& vp, const Viewport& scene) {
  const auto f = [](int v) { return static_cast<float>(v); };
  const float x0 = f(vp.x), y0 = f(vp.y), x1 = f(vp.x + vp.width), y1 = f(vp.y + vp.height);
  const float sx0 = f(scene.x), sy0 = f(scene.y), sx1 = f(scene.x + scene.width), sy1 = f(scene.y + scene.height);
  if (sy0 > y0) out.rect({x0, y0}, {x1, sy0}, palette::background);
  if (sy1 < y1) out.rect({x0, sy1}, {x1, y1}, palette::background);
  if (sx0 > x0) out.rect({x0, sy0}, {sx0, sy1}, palette::background);
  if (sx1 < x1) out.rect({sx1, sy0}, {x1, sy1}, palette::background);
}

}  // namespace

void paint_frame(DrawList& out, const FrameInput& in, const Viewport& vp, const Camera& cam) {
  if (!in.scenario || !in.run || in.run->frames() == 0) return;
  const Scenario& s = *in.scenario;
  const Recording& rec = *in.run;
  const DrawOptions o = fit_decorations(vp, in.options, out.font());
  const std::size_t frame = rec.frame_at(in.time);
  const std::size_t n = rec.aircraft;
  const bool few = n <= kFewAircraft;
  const Viewport scene = scene_viewport(vp, o, out.font());
  const float glyph = glyph_size(s, cam);

  paint_grid(out, scene, cam);
  if (in.ghost && in.ghost->frames() > 0 && in.ghost->aircraft == n) {
    const std::size_t gf = in.ghost->frame_at(in.time);
    if (o.trails) paint_trails(out, *in.ghost, gf, scene, cam, 90, true, 2.0f);
    paint_glyphs(out, *in.ghost, gf, scene, cam, glyph, true);
  }
  if (o.markers && n <= kCrowd) paint_markers(out, s, scene, cam);
  if (o.trails) {
    const bool aa = out.antialias();
    out.set_antialias(aa && few);  // thousands of 1 px trails: the fringe triples the cost
    paint_trails(out, rec, frame, scene, cam, few ? 220 : 110, false, few ? 2.5f : 1.0f);
    out.set_antialias(aa);
  }
  // r/2 around each aircraft: two circles overlap exactly when the pair is unsafe.
  const float radius_px = static_cast<float>(0.5 * s.model.radius * cam.pixels_per_metre);
  if (o.safety_radius && n <= 200 && radius_px >= 4.0f)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t a = rec.at(frame, i);
      if (rec.mode[a] == Mode::arrived) continue;
      out.circle(to_pixel(cam, scene, rec.x[a], rec.y[a]), radius_px, 1.5f,
                 with_alpha(mode_colour(rec.mode[a]), 110));
    }
  if (o.pair_lines) paint_pair_lines(out, rec, frame, scene, cam, {1.5f, 6.0f, 5.0f, 200});
  const auto pixel_of = [&](std::size_t i) {
    const std::size_t a = rec.at(frame, i);
    return to_pixel(cam, scene, rec.x[a], rec.y[a]);
  };
  if (o.selected >= 0 && static_cast<std::size_t>(o.selected) < n)
    paint_filter_arcs(out, rec, frame, o.selected, pixel_of(static_cast<std::size_t>(o.selected)), glyph);
  if (o.headings && few)
    for (std::size_t i = 0; i < n; ++i) paint_headings(out, rec, frame, i, pixel_of(i), glyph);
  if (o.aircraft) paint_glyphs(out, rec, frame, scene, cam, glyph, false);
  if (o.labels && few)
    for (std::size_t i = 0; i < n && i < s.aircraft.size(); ++i) {
      const AircraftDef& def = s.aircraft[i];
      const Point p = o.aircraft ? pixel_of(i) : to_pixel(cam, scene, def.target[0], def.target[1]);
      out.text({p.x + glyph * 0.6f + 4.0f, p.y - glyph * 0.6f - 2.0f}, s.aircraft[i].name, 14,
               series_colour(i));
    }

  // The world stays inside the scene: a camera that follows one aircraft (render
  // --zoom) leaves the rest of the world around it, under the header and the plot.
  mask_outside(out, vp, scene);
  if (o.header) paint_header(out, in, vp, rec.time[frame]);
  if (o.opinion_plot) {
    const int h = plot_height(vp);
    OpinionPlot plot;
    plot.min = {static_cast<float>(vp.x + 8), static_cast<float>(vp.y + vp.height - h + 6)};
    plot.max = {static_cast<float>(vp.x + vp.width - 8), static_cast<float>(vp.y + vp.height - 6)};
    plot.time_span = o.plot_time_span > 0.0 ? o.plot_time_span : rec.end_time();
    plot.z_limit = o.plot_z_limit;
    plot.upto_frame = frame;
    paint_opinion_plot(out, s, rec, plot);
  }
  if (o.legend) {
    LegendItems items = legend_items(o);  // only what this frame draws
    items.ghost = in.ghost != nullptr;
    items.headings = o.headings && few;
    items.markers = o.markers && n <= kCrowd;
    items.safety_radius = o.safety_radius && n <= 200 && radius_px >= 4.0f;
    paint_legend(out, {static_cast<float>(vp.x), static_cast<float>(scene.y + scene.height)},
                 static_cast<float>(vp.width), items);
  }
}

bool paint_pair_lines(DrawList& out, const Recording& rec, std::size_t frame, const Viewport& vp,
                      const Camera& cam, DashStyle style) {
  bool drew = false;
  for (int q = rec.pair_begin[frame]; q < rec.pair_begin[frame + 1]; ++q) {
    const RecordedPair& p = rec.pairs[static_cast<std::size_t>(q)];
    if (!p.opinion_active) continue;
    const std::size_t a = rec.at(frame, static_cast<std::size_t>(p.i));
    const std::size_t b = rec.at(frame, static_cast<std::size_t>(p.j));
    out.dashed_line(to_pixel(cam, vp, rec.x[a], rec.y[a]), to_pixel(cam, vp, rec.x[b], rec.y[b]),
                    style.width, style.dash, style.gap, with_alpha(palette::pair_line, style.alpha));
    drew = true;
  }
  return drew;
}

}  // namespace sidestep::render
