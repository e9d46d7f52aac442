#include "opinion_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace sidestep::render {

double nice_step(double range, int ticks) {
  if (!(range > 0.0)) return 1.0;
  const double raw = range / std::max(1, ticks);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

double opinion_limit(const Recording& rec) {
  float largest = 0.0f;
  for (float v : rec.opinion) largest = std::max(largest, std::abs(v));
  return opinion_limit(largest);
}

double opinion_limit(double largest_abs_z) {
  const double z = std::max(0.1, largest_abs_z);
  const double step = nice_step(z, 4);
  return std::ceil(z / step - 1e-9) * step;
}

std::vector<float> spread_labels(const std::vector<float>& wanted, float lo, float hi,
                                 float spacing) {
  const std::size_t n = wanted.size();
  if (n == 0 || static_cast<float>(n - 1) * spacing > hi - lo) return {};
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return wanted[a] < wanted[b]; });
  std::vector<float> y(n);
  float floor_y = lo - spacing;  // down from the top: each at least spacing below the last
  for (std::size_t i : order) floor_y = y[i] = std::max(std::max(wanted[i], lo), floor_y + spacing);
  float ceiling = hi + spacing;  // then up from the bottom where that ran past hi
  for (auto it = order.rbegin(); it != order.rend(); ++it)
    ceiling = y[*it] = std::min(y[*it], ceiling - spacing);
  return y;
}

static std::string format_tick(double v, double step) {
  char buf[32];
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

void paint_opinion_plot(DrawList& out, const Scenario& s, const Recording& rec,
                        const OpinionPlot& plot) {
  const float left = plot.min.x + 44, right = plot.max.x - 12;
  const float top = plot.min.y + 18, bottom = plot.max.y - 26;
  if (right - left < 40 || bottom - top < 10) return;
  out.rect(plot.min, plot.max, palette::panel);
  const double span = plot.time_span > 0.0 ? plot.time_span : std::max(rec.end_time(), 1e-3);
  const double zl = plot.z_limit > 0.0 ? plot.z_limit : opinion_limit(rec);
  const auto px = [&](double t) { return static_cast<float>(left + (right - left) * t / span); };
  const auto py = [&](double z) {
    return static_cast<float>(0.5 * (top + bottom) - 0.5 * (bottom - top) * z / zl);
  };

  // Axes, grid and ticks.
  const double zstep = nice_step(2 * zl, std::max(1, static_cast<int>((bottom - top) / 40)));
  for (double z = std::ceil(-zl / zstep - 1e-9) * zstep; z <= zl + 1e-9; z += zstep) {
    const float y = py(z);
    out.line({left, y}, {right, y}, 1.0f, std::abs(z) < 1e-9 ? palette::muted : palette::grid);
    out.text({left - 6, y + 4}, format_tick(z, zstep), 12, palette::muted, Align::right);
  }
  const double tstep = nice_step(span, 8);
  const float label_w = out.text_width("t (s)", 12);
  for (double t = 0.0; t <= span + 1e-9; t += tstep) {
    const float x = px(t);
    out.line({x, bottom}, {x, bottom + 4}, 1.0f, palette::muted);
    if (x < right - label_w - 14)  // keep clear of the axis label
      out.text({x, bottom + 16}, format_tick(t, tstep), 12, palette::muted, Align::center);
  }
  out.line({left, bottom}, {right, bottom}, 1.0f, palette::muted);
  out.line({left, top}, {left, bottom}, 1.0f, palette::muted);
  out.text({right, bottom + 16}, "t (s)", 12, palette::muted, Align::right);
  out.text({left + 6, plot.min.y + 14}, "opinion z", 12, palette::ink);

  // One polyline per aircraft, at most ~2 points per pixel column.
  const std::size_t n = std::min(rec.aircraft, plot.max_series);
  const std::size_t last = std::min(plot.upto_frame, rec.frames() ? rec.frames() - 1 : 0);
  const double columns = std::max(1.0, static_cast<double>(right - left));
  if (!s.opinion.enabled)
    out.text({0.5f * (left + right), top + 0.25f * (bottom - top)}, "opinions off (filter only)", 14,
             palette::muted, Align::center);
  std::vector<Point> label_at;  // line ends, for the names
  const std::size_t stride = std::max<std::size_t>(
      1, static_cast<std::size_t>(static_cast<double>(last + 1) / (2.0 * columns)));
  for (std::size_t i = 0; i < n && rec.frames() > 0; ++i) {
    const Rgba c = series_colour(i);
    Point prev{px(rec.time[0]), py(std::clamp<double>(rec.opinion[rec.at(0, i)], -zl, zl))};
    for (std::size_t k = std::min(stride, last); last > 0; k = std::min(k + stride, last)) {
      const Point p{px(rec.time[k]), py(std::clamp<double>(rec.opinion[rec.at(k, i)], -zl, zl))};
      out.line(prev, p, 2.0f, c);
      prev = p;
      if (k == last) break;
    }
    label_at.push_back(prev);
  }
  // Names at the line ends, spread vertically so that they neither overlap nor leave the
  // box (none if they do not fit: a short strip with many aircraft; none with opinions
  // off, where every line is z = 0 under the "opinions off" note).
  if (s.opinion.enabled && n <= 8 && n <= s.aircraft.size()) {
    std::vector<float> wanted(n);
    for (std::size_t i = 0; i < n; ++i) wanted[i] = label_at[i].y + 4.0f;  // baseline
    const std::vector<float> y = spread_labels(wanted, plot.min.y + 12.0f, plot.max.y - 3.0f, 13.0f);
    for (std::size_t i = 0; i < y.size(); ++i)
      out.text({label_at[i].x + 4, y[i]}, s.aircraft[i].name, 12, series_colour(i));
  }
  if (plot.time_marker && rec.frames() > 0) {
    const float x = px(rec.time[last]);
    out.line({x, top}, {x, bottom}, 1.0f, with_alpha(palette::ink, 90));
  }
  if (rec.aircraft > n) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "first %zu of %zu aircraft", n, rec.aircraft);
    out.text({right, top + 10}, buf, 12, palette::muted, Align::right);
  }
}

}  // namespace sidestep::render
