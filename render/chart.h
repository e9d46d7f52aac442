#pragma once
// Simple scientific charts drawn on the CPU: line charts (polylines, dashed lines,
// markers, legend) and heat maps (filled cells with a colour bar). Used for the
// bifurcation diagram, the sweep maps and the report's figures.
#include <optional>
#include <string>
#include <vector>

#include "canvas.h"

namespace sidestep::chart {

enum class Shape { none, circle, square, star, cross };

struct Series {
  std::string label;            // empty: not in the legend
  std::vector<double> x, y;     // a NaN breaks the polyline
  Rgb colour{31, 119, 180};
  double width = 2.0;           // px; 0: markers only
  bool dashed = false;
  Shape marker = Shape::none;   // drawn at every point
  double marker_size = 4.0;     // px, radius
};

// A single labelled point (e.g. the bifurcation point, a start or a target).
struct Mark {
  double x = 0.0, y = 0.0;
  std::string label;  // in the legend if non-empty
  Rgb colour{0, 0, 0};
  Shape shape = Shape::star;
  double size = 8.0;  // px, radius
};

struct Range {
  double low = 0.0, high = 1.0;
};

// Where a legend goes. outside_right (line charts) keeps it off the data: the frame
// narrows to make room, and an equal-aspect chart widens its y range instead.
// quietest is the inside corner that hides the fewest points of a line chart, or
// the cells whose values vary least in a heat map (never a mark while one is free).
enum class Corner { top_right, top_left, bottom_right, bottom_left, outside_right, quietest };

struct LineChart {
  std::string title, x_label, y_label;
  // Default: the data's extent, padded; with only x_range given, y fits the points
  // whose x lies in it.
  std::optional<Range> x_range, y_range;
  bool equal_aspect = false;              // same scale on both axes (trajectories)
  std::vector<Series> series;
  std::vector<Mark> marks;
  std::vector<double> zero_lines_y;       // thin horizontal reference lines
  Corner legend = Corner::top_right;
  // Zoomed views drawn inside the frame, each in the free corner that hides the
  // fewest data points; the span of x each one shows is shaded on this chart.
  std::vector<LineChart> insets;
  double inset_width = 0.45, inset_height = 0.5;  // fractions of the frame
};

// Values row-major: value(ix, iy) = values[iy * nx + ix]; iy = 0 is the bottom row.
// Cell (ix, iy) spans x0 + ix dx .. x0 + (ix + 1) dx, likewise in y. NaN: grey, "no data".
struct HeatMap {
  std::string title, x_label, y_label, value_label;
  int nx = 0, ny = 0;
  double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;  // outer edges of the grid
  std::vector<double> values;
  std::optional<Range> value_range;  // default: min..max of the finite values
  // Blue-white-red instead of viridis, white at 0: negative values shade towards
  // value_range.low and positive ones towards value_range.high, each side on its
  // own scale (a -80 % corner does not wash out a +15 % region).
  bool diverging = false;
  std::vector<Mark> marks;
  Corner legend = Corner::quietest;
};

Image draw_line_chart(const LineChart& c, const Font& font, int width = 900, int height = 600);
Image draw_heat_map(const HeatMap& m, const Font& font, int width = 900, int height = 700);

// Tick positions between low and high at a 1-2-5 step, about `target` of them.
std::vector<double> nice_ticks(double low, double high, int target = 6);

// A colour palette for series, cycling.
Rgb palette(int index);

}  // namespace sidestep::chart
