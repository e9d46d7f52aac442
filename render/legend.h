#pragma once
// The legend: mode colours, markers, lines, arrows and arcs, laid out in rows that
// wrap to the width given (a strip below the scene).
#include "draw_list.h"
#include "font_atlas.h"

namespace sidestep::render {

struct LegendItems {
  bool modes = true, markers = true, pair_line = true;
  bool safety_radius = true;
  bool headings = true;  // the three heading arrows
  bool nominal_arrow = false;  // only the opinion-guided arrow (figures)
  bool arcs = false;     // the selected aircraft's filter arcs
  bool ghost = false;
};

struct DrawOptions;
// The entries that go with the drawing options.
LegendItems legend_items(const DrawOptions& options);

// The strip's height in pixels for a given width.
float legend_height(const FontAtlas& font, float width, const LegendItems& items);
// Draws the legend into the strip from `min`, `width` pixels wide.
void paint_legend(DrawList& out, Point min, float width, const LegendItems& items);

}  // namespace sidestep::render
