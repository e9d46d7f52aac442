#pragma once
// The pieces line charts and heat maps share: the plot frame, axes with ticks,
// markers, clipping and the legend box. Internal to render/ (chart.h is the API).
#include <string>
#include <vector>

#include "chart.h"

namespace sidestep::chart::parts {

inline constexpr Rgb kWhite{255, 255, 255}, kBlack{0, 0, 0}, kGrid{225, 225, 225},
    kAxis{60, 60, 60};
inline constexpr double kTitlePx = 20, kLabelPx = 16, kTickPx = 13;

// Maps data to pixels inside the plot frame.
struct Frame {
  double left, top, right, bottom;  // px
  Range x, y;
  double px(double v) const { return left + (v - x.low) / (x.high - x.low) * (right - left); }
  double py(double v) const { return bottom - (v - y.low) / (y.high - y.low) * (bottom - top); }
};

// A tick value with as many decimals as its step needs.
std::string tick_text(double v, double step);

// The data extent with 5 % padding (a unit range around a single value).
Range padded(double low, double high);

void draw_axes(Image& img, const Frame& f, const Font& font, const std::string& x_label,
               const std::string& y_label, const std::string& title, bool grid);

void draw_shape(Image& img, Shape s, double x, double y, double r, Rgb c);

// Clips a segment to the frame (Liang-Barsky); false if nothing is left.
bool clip(const Frame& f, double& x0, double& y0, double& x1, double& y1);

struct LegendEntry {
  std::string label;
  Rgb colour;
  bool line, dashed;
  Shape shape;
};

// Size in px of the legend box for these entries.
double legend_width(const Font& font, const std::vector<LegendEntry>& e);
double legend_height(const std::vector<LegendEntry>& e);

// The top-left pixel of a w x h box `gap` px inside the frame at an inside corner.
struct Point {
  double x, y;
};
Point corner_origin(const Frame& f, Corner corner, double w, double h, double gap);

// The four inside corners, in the order placement prefers them.
inline constexpr Corner kInsideCorners[] = {Corner::top_right, Corner::top_left, Corner::bottom_right,
                                            Corner::bottom_left};

// The box inside the frame at `corner`, or just right of the frame for outside_right.
void draw_legend(Image& img, const Frame& f, const Font& font, const std::vector<LegendEntry>& e,
                 Corner corner);

}  // namespace sidestep::chart::parts
