#include "chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace sidestep::chart {

namespace {

constexpr Rgb kWhite{255, 255, 255}, kBlack{0, 0, 0}, kGrid{225, 225, 225}, kAxis{60, 60, 60};
constexpr double kTitlePx = 20, kLabelPx = 16, kTickPx = 13;

// Maps data to pixels inside the plot frame.
struct Frame {
  double left, top, right, bottom;  // px
  Range x, y;
  double px(double v) const { return left + (v - x.low) / (x.high - x.low) * (right - left); }
  double py(double v) const { return bottom - (v - y.low) / (y.high - y.low) * (bottom - top); }
};

std::string tick_text(double v, double step) {
  char buf[32];
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < step * 1e-6 ? 0.0 : v);
  return buf;
}

Range padded(double low, double high) {
  if (!std::isfinite(low) || !std::isfinite(high)) return {0.0, 1.0};
  if (high - low < 1e-12) return {low - 1.0, high + 1.0};
  const double pad = 0.05 * (high - low);
  return {low - pad, high + pad};
}

void draw_axes(Image& img, const Frame& f, const Font& font, const std::string& x_label,
               const std::string& y_label, const std::string& title, bool grid) {
  const std::vector<double> xt = nice_ticks(f.x.low, f.x.high), yt = nice_ticks(f.y.low, f.y.high);
  const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1.0, ys = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double v : xt) {
    const double x = f.px(v);
    if (grid) draw_line(img, x, f.top, x, f.bottom, 1.0, kGrid);
    draw_line(img, x, f.bottom, x, f.bottom + 5, 1.0, kAxis);
    font.draw(img, tick_text(v, xs), x, f.bottom + 20, kTickPx, kAxis, Align::centre);
  }
  for (double v : yt) {
    const double y = f.py(v);
    if (grid) draw_line(img, f.left, y, f.right, y, 1.0, kGrid);
    draw_line(img, f.left - 5, y, f.left, y, 1.0, kAxis);
    font.draw(img, tick_text(v, ys), f.left - 8, y + kTickPx * 0.35, kTickPx, kAxis, Align::right);
  }
  draw_line(img, f.left, f.bottom, f.right, f.bottom, 1.2, kAxis);
  draw_line(img, f.left, f.top, f.left, f.bottom, 1.2, kAxis);
  draw_line(img, f.right, f.top, f.right, f.bottom, 1.2, kAxis);
  draw_line(img, f.left, f.top, f.right, f.top, 1.2, kAxis);
  font.draw(img, x_label, (f.left + f.right) / 2, f.bottom + 46, kLabelPx, kBlack, Align::centre);
  font.draw(img, y_label, f.left - 58, (f.top + f.bottom) / 2, kLabelPx, kBlack, Align::centre,
            true);
  font.draw(img, title, (f.left + f.right) / 2, f.top - 14, kTitlePx, kBlack, Align::centre);
}

void draw_shape(Image& img, Shape s, double x, double y, double r, Rgb c) {
  switch (s) {
    case Shape::none: return;
    case Shape::circle: fill_circle(img, x, y, r, c); return;
    case Shape::square: fill_rect(img, x - r, y - r, x + r, y + r, c); return;
    case Shape::cross:
      draw_line(img, x - r, y - r, x + r, y + r, 2.0, c);
      draw_line(img, x - r, y + r, x + r, y - r, 2.0, c);
      return;
    case Shape::star: {
      std::vector<double> xy;
      for (int k = 0; k < 10; ++k) {
        const double a = -std::numbers::pi / 2 + k * std::numbers::pi / 5, rr = k % 2 ? r * 0.45 : r;
        xy.push_back(x + rr * std::cos(a));
        xy.push_back(y + rr * std::sin(a));
      }
      fill_polygon(img, xy, c);
      return;
    }
  }
}

// Clips a segment to the frame (Liang-Barsky); false if nothing is left.
bool clip(const Frame& f, double& x0, double& y0, double& x1, double& y1) {
  double t0 = 0, t1 = 1;
  const double dx = x1 - x0, dy = y1 - y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - f.left, f.right - x0, y0 - f.top, f.bottom - y0};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  if (t0 > t1) return false;
  const double ax = x0 + t0 * dx, ay = y0 + t0 * dy;
  x1 = x0 + t1 * dx, y1 = y0 + t1 * dy, x0 = ax, y0 = ay;
  return true;
}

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

struct LegendEntry {
  std::string label;
  Rgb colour;
  bool line, dashed;
  Shape shape;
};

void draw_legend(Image& img, const Frame& f, const Font& font, const std::vector<LegendEntry>& e,
                 Corner corner) {
  if (e.empty()) return;
  double w = 0;
  for (const LegendEntry& l : e) w = std::max(w, font.text_width(l.label, kTickPx));
  const double row = 20, box_w = w + 52, box_h = row * e.size() + 8;
  const bool right = corner == Corner::top_right || corner == Corner::bottom_right;
  const bool top = corner == Corner::top_right || corner == Corner::top_left;
  const double x0 = right ? f.right - box_w - 8 : f.left + 8;
  const double y0 = top ? f.top + 8 : f.bottom - box_h - 8;
  fill_rect(img, x0, y0, x0 + box_w, y0 + box_h, kWhite);
  for (double t : {0.0, 1.0}) {
    draw_line(img, x0, y0 + t * box_h, x0 + box_w, y0 + t * box_h, 1.0, kAxis);
    draw_line(img, x0 + t * box_w, y0, x0 + t * box_w, y0 + box_h, 1.0, kAxis);
  }
  for (std::size_t i = 0; i < e.size(); ++i) {
    const double y = y0 + 4 + row * (i + 0.5);
    if (e[i].line && e[i].dashed) {
      draw_line(img, x0 + 6, y, x0 + 16, y, 2.0, e[i].colour);
      draw_line(img, x0 + 22, y, x0 + 32, y, 2.0, e[i].colour);
    } else if (e[i].line) {
      draw_line(img, x0 + 6, y, x0 + 32, y, 2.0, e[i].colour);
    }
    draw_shape(img, e[i].shape, x0 + 19, y, 6.5, kAxis);
    draw_shape(img, e[i].shape, x0 + 19, y, 5, e[i].colour);
    font.draw(img, e[i].label, x0 + 40, y + kTickPx * 0.35, kTickPx, kBlack);
  }
}

// Viridis, by a short table and linear interpolation.
Rgb viridis(double t) {
  static constexpr double k[9][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},
                                     {44, 113, 142}, {33, 144, 141}, {39, 173, 129},
                                     {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 8.0;
  const int i = std::min(7, static_cast<int>(t));
  const double u = t - i;
  auto mix = [&](int c) { return static_cast<std::uint8_t>(std::lround(k[i][c] + u * (k[i + 1][c] - k[i][c]))); };
  return {mix(0), mix(1), mix(2)};
}

Rgb diverging(double t) {  // t in [0, 1], 0.5 white
  t = std::clamp(t, 0.0, 1.0);
  const Rgb blue{33, 102, 172}, red{178, 24, 43};
  const Rgb& end = t < 0.5 ? blue : red;
  const double u = std::abs(t - 0.5) * 2.0;
  auto mix = [&](std::uint8_t e) { return static_cast<std::uint8_t>(std::lround(255 + u * (e - 255))); };
  return {mix(end.r), mix(end.g), mix(end.b)};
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
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  for (const Series& s : c.series)
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
        x_lo = std::min(x_lo, s.x[i]), x_hi = std::max(x_hi, s.x[i]),
        y_lo = std::min(y_lo, s.y[i]), y_hi = std::max(y_hi, s.y[i]);
  for (const Mark& m : c.marks)
    x_lo = std::min(x_lo, m.x), x_hi = std::max(x_hi, m.x), y_lo = std::min(y_lo, m.y),
    y_hi = std::max(y_hi, m.y);
  Frame f{82, 44, width - 24.0, height - 64.0, c.x_range.value_or(padded(x_lo, x_hi)),
          c.y_range.value_or(padded(y_lo, y_hi))};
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
  draw_axes(img, f, font, c.x_label, c.y_label, c.title, true);
  for (double y : c.zero_lines_y)
    if (y >= f.y.low && y <= f.y.high) draw_line(img, f.left, f.py(y), f.right, f.py(y), 1.0, kAxis);
  std::vector<LegendEntry> legend;
  for (const Series& s : c.series) {
    draw_series(img, f, s);
    if (!s.label.empty()) legend.push_back({s.label, s.colour, s.width > 0, s.dashed, s.marker});
  }
  for (const Mark& m : c.marks) {
    const double x = f.px(m.x), y = f.py(m.y);
    draw_shape(img, m.shape, x, y, m.size + 1.5, kAxis);
    draw_shape(img, m.shape, x, y, m.size, m.colour);
    if (!m.label.empty()) legend.push_back({m.label, m.colour, false, false, m.shape});
  }
  draw_legend(img, f, font, legend, c.legend);
  return img;
}

Image draw_heat_map(const HeatMap& m, const Font& font, int width, int height) {
  Image img(width, height, kWhite);
  double lo = INFINITY, hi = -INFINITY;
  for (double v : m.values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  Range vr = m.value_range.value_or(Range{std::isfinite(lo) ? lo : 0.0, std::isfinite(hi) ? hi : 1.0});
  if (vr.high - vr.low < 1e-12) vr.high = vr.low + 1.0;
  Frame f{82, 44, width - 130.0, height - 64.0, {m.x0, m.x1}, {m.y0, m.y1}};
  auto colour = [&](double v) {
    const double t = (v - vr.low) / (vr.high - vr.low);
    return m.diverging ? diverging(t) : viridis(t);
  };
  const double dx = (m.x1 - m.x0) / m.nx, dy = (m.y1 - m.y0) / m.ny;
  for (int iy = 0; iy < m.ny; ++iy)
    for (int ix = 0; ix < m.nx; ++ix) {
      const double v = m.values[static_cast<std::size_t>(iy) * m.nx + ix];
      // Edges snapped to whole pixels: neighbouring cells meet without a seam.
      fill_rect(img, std::round(f.px(m.x0 + ix * dx)), std::round(f.py(m.y0 + (iy + 1) * dy)),
                std::round(f.px(m.x0 + (ix + 1) * dx)), std::round(f.py(m.y0 + iy * dy)),
                std::isfinite(v) ? colour(v) : Rgb{190, 190, 190});
    }
  draw_axes(img, f, font, m.x_label, m.y_label, m.title, false);
  std::vector<LegendEntry> legend;
  for (const Mark& k : m.marks) {
    draw_shape(img, k.shape, f.px(k.x), f.py(k.y), k.size + 1.5, kAxis);
    draw_shape(img, k.shape, f.px(k.x), f.py(k.y), k.size, k.colour);
    if (!k.label.empty()) legend.push_back({k.label, k.colour, false, false, k.shape});
  }
  draw_legend(img, f, font, legend, m.legend);
  // The colour bar with its own ticks and label.
  const double bx0 = f.right + 22, bx1 = bx0 + 18;
  for (int y = static_cast<int>(f.top); y < static_cast<int>(f.bottom); ++y) {
    const double t = (f.bottom - (y + 0.5)) / (f.bottom - f.top);
    fill_rect(img, bx0, y, bx1, y + 1, colour(vr.low + t * (vr.high - vr.low)));
  }
  draw_line(img, bx0, f.top, bx1, f.top, 1.0, kAxis);
  draw_line(img, bx0, f.bottom, bx1, f.bottom, 1.0, kAxis);
  draw_line(img, bx0, f.top, bx0, f.bottom, 1.0, kAxis);
  draw_line(img, bx1, f.top, bx1, f.bottom, 1.0, kAxis);
  const std::vector<double> ticks = nice_ticks(vr.low, vr.high, 5);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  for (double v : ticks) {
    const double y = f.bottom - (v - vr.low) / (vr.high - vr.low) * (f.bottom - f.top);
    draw_line(img, bx1, y, bx1 + 4, y, 1.0, kAxis);
    font.draw(img, tick_text(v, step), bx1 + 7, y + kTickPx * 0.35, kTickPx, kAxis);
  }
  font.draw(img, m.value_label, width - 12.0, (f.top + f.bottom) / 2, kLabelPx, kBlack,
            Align::centre, true);
  return img;
}

}  // namespace sidestep::chart
