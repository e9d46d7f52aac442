#include "chart.h"

#include <algorithm>
#include <cmath>

#include "chart_parts.h"

namespace sidestep::chart {

using namespace parts;

namespace {

void draw_series(Image& img, const Frame& f, const Series& s) {
  double dash_phase = 0.0;
  constexpr double kDash = 9.0, kGap = 6.0;
  for (std::size_t i = 0; i + 1 < s.x.size() && s.width > 0; ++i) {
    if (!std::isfinite(s.x[i] + s.y[i] + s.x[i + 1] + s.y[i + 1])) continue;
    double x0 = f.px(s.x[i]), y0 = f.py(s.y[i]), x1 = f.px(s.x[i + 1]), y1 = f.py(s.y[i + 1]);
    if (!clip(f, x0, y0, x1, y1)) continue;
    if (!s.dashed) {
      draw_line(img, x0, y0, x1, y1, s.width, s.colour);
      continue;
    }
    const double len = std::hypot(x1 - x0, y1 - y0);
    for (double t = 0; t < len;) {  // walk the dash pattern along the segment
      const double in = std::fmod(dash_phase, kDash + kGap);
      const double piece = in < kDash ? std::min(kDash - in, len - t) : std::min(kDash + kGap - in, len - t);
      if (in < kDash && len > 0)
        draw_line(img, x0 + (x1 - x0) * t / len, y0 + (y1 - y0) * t / len,
                  x0 + (x1 - x0) * (t + piece) / len, y0 + (y1 - y0) * (t + piece) / len,
                  s.width, s.colour);
      t += piece, dash_phase += piece;
    }
  }
  for (std::size_t i = 0; i < s.x.size() && s.marker != Shape::none; ++i) {
    const double x = f.px(s.x[i]), y = f.py(s.y[i]);
    if (std::isfinite(x + y) && x >= f.left && x <= f.right && y >= f.top && y <= f.bottom)
      draw_shape(img, s.marker, x, y, s.marker_size, s.colour);
  }
}

// The extent of the data: every finite point and mark, or with only x_range
// given, those whose x lies in it.
void data_extent(const LineChart& c, Range& x, Range& y) {
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  auto take = [&](double px, double py) {
    if (!std::isfinite(px) || !std::isfinite(py)) return;
    if (c.x_range && (px < c.x_range->low || px > c.x_range->high)) return;
    x_lo = std::min(x_lo, px), x_hi = std::max(x_hi, px), y_lo = std::min(y_lo, py), y_hi = std::max(y_hi, py);
  };
  for (const Series& s : c.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) take(s.x[i], s.y[i]);
  for (const Mark& m : c.marks) take(m.x, m.y);
  x = c.x_range.value_or(padded(x_lo, x_hi));
  y = c.y_range.value_or(padded(y_lo, y_hi));
}

std::vector<LegendEntry> legend_entries(const LineChart& c) {
  std::vector<LegendEntry> out;
  for (const Series& s : c.series)
    if (!s.label.empty()) out.push_back({s.label, s.colour, s.width > 0, s.dashed, s.marker});
  for (const Mark& m : c.marks)
    if (!m.label.empty()) out.push_back({m.label, m.colour, false, false, m.shape});
  return out;
}

// How many of the chart's points fall in the pixel rectangle [x0, x1] x [y0, y1].
int points_inside(const LineChart& c, const Frame& f, double x0, double y0, double x1, double y1) {
  int n = 0;
  auto count = [&](double vx, double vy) {
    const double px = f.px(vx), py = f.py(vy);
    n += px >= x0 && px <= x1 && py >= y0 && py <= y1;
  };
  for (const Series& s : c.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) count(s.x[i], s.y[i]);
  for (const Mark& m : c.marks) count(m.x, m.y);
  return n;
}

// The inside corner where a w x h box hides the fewest points; `taken` is skipped.
Corner emptiest_corner(const LineChart& c, const Frame& f, double w, double h, double gap, Corner taken) {
  Corner best = Corner::top_right;
  int fewest = -1;
  for (Corner k : kInsideCorners) {
    if (k == taken) continue;
    const auto [x, y] = corner_origin(f, k, w, h, gap);
    const int n = points_inside(c, f, x, y, x + w, y + h);
    if (fewest < 0 || n < fewest) fewest = n, best = k;
  }
  return best;
}

void paste(Image& dst, const Image& src, int x0, int y0) {
  for (int y = 0; y < src.height; ++y)
    for (int x = 0; x < src.width; ++x) {
      const std::uint8_t* p = &src.rgb[(static_cast<std::size_t>(y) * src.width + x) * 3];
      blend(dst, x0 + x, y0 + y, {p[0], p[1], p[2]}, 1.0);
    }
}

// Each inset in the corner (not the legend's) that hides the fewest points, framed.
void draw_insets(Image& img, const Frame& f, const LineChart& c, const Font& font, Corner legend) {
  constexpr double kGap = 10;  // px between the inset and the frame
  for (const LineChart& inset : c.insets) {
    const int w = static_cast<int>(c.inset_width * (f.right - f.left));
    const int h = static_cast<int>(c.inset_height * (f.bottom - f.top));
    const auto [fx, fy] = corner_origin(f, emptiest_corner(c, f, w, h, kGap, legend), w, h, kGap);
    const int x = static_cast<int>(fx), y = static_cast<int>(fy);
    paste(img, draw_line_chart(inset, font, w, h), x, y);
    for (double t : {0.0, 1.0}) {
      draw_line(img, x, y + t * h, x + w, y + t * h, 1.0, kAxis);
      draw_line(img, x + t * w, y, x + t * w, y + h, 1.0, kAxis);
    }
  }
}

}  // namespace

std::vector<double> nice_ticks(double low, double high, int target) {
  std::vector<double> out;
  if (!(high > low)) return {low};
  const double raw = (high - low) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})  // no 2.5: its ticks would need one more decimal
    if (raw <= m * mag * 1.0001) {
      step = m * mag;
      break;
    }
  for (double v = std::ceil(low / step - 1e-9) * step; v <= high + step * 1e-9; v += step)
    out.push_back(v);
  return out;
}

Rgb palette(int index) {
  static constexpr Rgb k[] = {{31, 119, 180}, {214, 39, 40},  {44, 160, 44},  {255, 127, 14},
                              {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {23, 190, 207}};
  return k[static_cast<std::size_t>(index) % 8];
}

Image draw_line_chart(const LineChart& c, const Font& font, int width, int height) {
  Image img(width, height, kWhite);
  const std::vector<LegendEntry> legend = legend_entries(c);
  const bool outside = c.legend == Corner::outside_right && !legend.empty();
  Frame f{82, 44, width - 24.0 - (outside ? legend_width(font, legend) + 12 : 0.0), height - 64.0, {}, {}};
  data_extent(c, f.x, f.y);
  if (c.equal_aspect) {  // widen the tighter axis so one metre is as long on both
    const double sx = (f.right - f.left) / (f.x.high - f.x.low);
    const double sy = (f.bottom - f.top) / (f.y.high - f.y.low);
    if (sx > sy) {
      const double mid = (f.x.low + f.x.high) / 2, half = (f.right - f.left) / sy / 2;
      f.x = {mid - half, mid + half};
    } else {
      const double mid = (f.y.low + f.y.high) / 2, half = (f.bottom - f.top) / sx / 2;
      f.y = {mid - half, mid + half};
    }
  }
  for (const LineChart& inset : c.insets)  // shade the span each inset zooms into
    if (inset.x_range)
      fill_rect(img, std::max(f.left, f.px(inset.x_range->low)), f.top,
                std::min(f.right, f.px(inset.x_range->high)), f.bottom, {255, 236, 179});
  draw_axes(img, f, font, c.x_label, c.y_label, c.title, true);
  for (double y : c.zero_lines_y)
    if (y >= f.y.low && y <= f.y.high) draw_line(img, f.left, f.py(y), f.right, f.py(y), 1.0, kAxis);
  for (const Series& s : c.series) draw_series(img, f, s);
  for (const Mark& m : c.marks) {
    const double x = f.px(m.x), y = f.py(m.y);
    draw_shape(img, m.shape, x, y, m.size + 1.5, kAxis);
    draw_shape(img, m.shape, x, y, m.size, m.colour);
  }
  const Corner corner = c.legend == Corner::quietest
                            ? emptiest_corner(c, f, legend_width(font, legend), legend_height(legend), 8,
                                              Corner::outside_right)
                            : c.legend;
  draw_legend(img, f, font, legend, corner);
  draw_insets(img, f, c, font, corner);
  return img;
}

}  // namespace sidestep::chart
