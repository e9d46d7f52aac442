// Heat maps: filled cells with a colour bar (viridis, or diverging about zero).
#include <algorithm>
#include <cmath>

#include "chart.h"
#include "chart_parts.h"

namespace sidestep::chart {

using namespace parts;

namespace {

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

Rgb blue_white_red(double t) {  // t in [0, 1], 0.5 white
  t = std::clamp(t, 0.0, 1.0);
  const Rgb blue{33, 102, 172}, red{178, 24, 43};
  const Rgb& end = t < 0.5 ? blue : red;
  const double u = std::abs(t - 0.5) * 2.0;
  auto mix = [&](std::uint8_t e) { return static_cast<std::uint8_t>(std::lround(255 + u * (e - 255))); };
  return {mix(end.r), mix(end.g), mix(end.b)};
}

// Value to colour-bar position in [0, 1]: linear for viridis; for a diverging map,
// 0 at 0.5 with each sign scaled to its own end of the range.
struct ColourScale {
  Range range;
  bool diverging = false;
  double position(double v) const {
    if (!diverging) return (v - range.low) / (range.high - range.low);
    if (v < 0) return range.low < 0 ? 0.5 - 0.5 * v / range.low : 0.5;
    return range.high > 0 ? 0.5 + 0.5 * v / range.high : 0.5;
  }
  Rgb colour(double v) const { return diverging ? blue_white_red(position(v)) : viridis(position(v)); }
  // Ticks at a 1-2-5 step; a diverging bar gets each side's own step.
  std::vector<std::pair<double, std::string>> ticks() const {
    std::vector<std::pair<double, std::string>> out;
    auto add = [&](double lo, double hi, int target) {
      const std::vector<double> t = nice_ticks(lo, hi, target);
      const double step = t.size() > 1 ? t[1] - t[0] : 1.0;
      for (double v : t)
        if (out.empty() || std::abs(v - out.back().first) > 1e-12) out.emplace_back(v, tick_text(v, step));
    };
    if (diverging && range.low < 0 && range.high > 0) {
      add(range.low, 0.0, 5);
      add(0.0, range.high, 5);
    } else {
      add(range.low, range.high, 5);
    }
    return out;
  }
};

ColourScale scale_of(const HeatMap& m) {
  double lo = INFINITY, hi = -INFINITY;
  for (double v : m.values)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  ColourScale s{m.value_range.value_or(Range{std::isfinite(lo) ? lo : 0.0, std::isfinite(hi) ? hi : 1.0}),
                m.diverging};
  if (s.diverging)  // centred on zero: white is always on the bar, even if every value has one sign
    s.range.low = std::min(s.range.low, 0.0), s.range.high = std::max(s.range.high, 0.0);
  if (s.range.high - s.range.low < 1e-12) s.range.high = s.range.low + 1.0;
  return s;
}

// The inside corner whose legend box would cover no mark and the least varying
// finite values.
Corner quietest_corner(const HeatMap& m, const Frame& f, double box_w, double box_h) {
  Corner best = Corner::top_right;
  double best_spread = INFINITY;  // ties, and marks everywhere: the first corner
  for (Corner k : kInsideCorners) {
    const auto [x0, y0] = corner_origin(f, k, box_w, box_h, 8);
    double lo = INFINITY, hi = -INFINITY;
    for (int iy = 0; iy < m.ny; ++iy)
      for (int ix = 0; ix < m.nx; ++ix) {
        const double cx0 = f.px(m.x0 + ix * (m.x1 - m.x0) / m.nx), cx1 = f.px(m.x0 + (ix + 1) * (m.x1 - m.x0) / m.nx);
        const double cy1 = f.py(m.y0 + iy * (m.y1 - m.y0) / m.ny), cy0 = f.py(m.y0 + (iy + 1) * (m.y1 - m.y0) / m.ny);
        const double v = m.values[static_cast<std::size_t>(iy) * m.nx + ix];
        if (cx1 < x0 || cx0 > x0 + box_w || cy1 < y0 || cy0 > y0 + box_h || !std::isfinite(v)) continue;
        lo = std::min(lo, v), hi = std::max(hi, v);
      }
    double spread = hi >= lo ? hi - lo : 0.0;
    for (const Mark& k : m.marks) {
      const double px = f.px(k.x), py = f.py(k.y);
      if (px + k.size >= x0 && px - k.size <= x0 + box_w && py + k.size >= y0 && py - k.size <= y0 + box_h)
        spread = INFINITY;  // never hide a mark while another corner is free of them
    }
    if (spread < best_spread) best_spread = spread, best = k;
  }
  return best;
}

}  // namespace

Image draw_heat_map(const HeatMap& m, const Font& font, int width, int height) {
  Image img(width, height, kWhite);
  const ColourScale scale = scale_of(m);
  Frame f{82, 44, width - 130.0, height - 64.0, {m.x0, m.x1}, {m.y0, m.y1}};
  const double dx = (m.x1 - m.x0) / m.nx, dy = (m.y1 - m.y0) / m.ny;
  for (int iy = 0; iy < m.ny; ++iy)
    for (int ix = 0; ix < m.nx; ++ix) {
      const double v = m.values[static_cast<std::size_t>(iy) * m.nx + ix];
      // Edges snapped to whole pixels: neighbouring cells meet without a seam.
      fill_rect(img, std::round(f.px(m.x0 + ix * dx)), std::round(f.py(m.y0 + (iy + 1) * dy)),
                std::round(f.px(m.x0 + (ix + 1) * dx)), std::round(f.py(m.y0 + iy * dy)),
                std::isfinite(v) ? scale.colour(v) : Rgb{190, 190, 190});
    }
  draw_axes(img, f, font, m.x_label, m.y_label, m.title, false);
  std::vector<LegendEntry> legend;
  for (const Mark& k : m.marks) {
    draw_shape(img, k.shape, f.px(k.x), f.py(k.y), k.size + 1.5, kAxis);
    draw_shape(img, k.shape, f.px(k.x), f.py(k.y), k.size, k.colour);
    if (!k.label.empty()) legend.push_back({k.label, k.colour, false, false, k.shape});
  }
  const Corner corner = m.legend == Corner::quietest
                            ? quietest_corner(m, f, legend_width(font, legend), legend_height(legend))
                            : m.legend;
  draw_legend(img, f, font, legend, corner);
  // The colour bar with its own ticks and label; position 0 at the bottom.
  const double bx0 = f.right + 22, bx1 = bx0 + 18;
  const double p_lo = scale.position(scale.range.low), p_hi = scale.position(scale.range.high);
  auto bar_y = [&](double p) { return f.bottom - (p - p_lo) / (p_hi - p_lo) * (f.bottom - f.top); };
  for (int y = static_cast<int>(f.top); y < static_cast<int>(f.bottom); ++y) {
    const double p = p_lo + (f.bottom - (y + 0.5)) / (f.bottom - f.top) * (p_hi - p_lo);
    const Rgb c = scale.diverging ? blue_white_red(p) : viridis(p);
    fill_rect(img, bx0, y, bx1, y + 1, c);
  }
  draw_line(img, bx0, f.top, bx1, f.top, 1.0, kAxis);
  draw_line(img, bx0, f.bottom, bx1, f.bottom, 1.0, kAxis);
  draw_line(img, bx0, f.top, bx0, f.bottom, 1.0, kAxis);
  draw_line(img, bx1, f.top, bx1, f.bottom, 1.0, kAxis);
  for (const auto& [v, text] : scale.ticks()) {
    const double y = bar_y(scale.position(v));
    draw_line(img, bx1, y, bx1 + 4, y, 1.0, kAxis);
    font.draw(img, text, bx1 + 7, y + kTickPx * 0.35, kTickPx, kAxis);
  }
  font.draw(img, m.value_label, width - 12.0, (f.top + f.bottom) / 2, kLabelPx, kBlack,
            Align::centre, true);
  return img;
}

}  // namespace sidestep::chart
