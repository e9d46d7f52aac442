#pragma once
// The legend box: mode colours, markers, lines, arrows and arcs.
#include "draw_list.h"

namespace sidestep::render {

struct LegendItems {
  bool modes = true, markers = true, pair_line = true;
  bool headings = true;  // the three heading arrows
  bool arcs = false;     // the selected aircraft's filter arcs
  bool ghost = false;
};

// Draws the legend with its top left at `at`; returns its size in pixels.
Point paint_legend(DrawList& out, Point at, const LegendItems& items);

}  // namespace sidestep::render
