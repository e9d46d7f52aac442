#include "chart_parts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace sidestep::chart::parts {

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

double legend_width(const Font& font, const std::vector<LegendEntry>& e) {
  double w = 0;
  for (const LegendEntry& l : e) w = std::max(w, font.text_width(l.label, kTickPx));
  return w + 52;
}

Point corner_origin(const Frame& f, Corner corner, double w, double h, double gap) {
  const bool right = corner == Corner::top_right || corner == Corner::bottom_right;
  const bool top = corner == Corner::top_right || corner == Corner::top_left;
  return {right ? f.right - w - gap : f.left + gap, top ? f.top + gap : f.bottom - h - gap};
}

double legend_height(const std::vector<LegendEntry>& e) { return 20.0 * e.size() + 8; }

void draw_legend(Image& img, const Frame& f, const Font& font, const std::vector<LegendEntry>& e,
                 Corner corner) {
  if (e.empty()) return;
  const double row = 20, box_w = legend_width(font, e), box_h = legend_height(e);
  const Point inside = corner_origin(f, corner, box_w, box_h, 8);
  const double x0 = corner == Corner::outside_right ? f.right + 12 : inside.x;
  const double y0 = corner == Corner::outside_right ? f.top + 8 : inside.y;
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

}  // namespace sidestep::chart::parts
