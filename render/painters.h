#pragma once
// The drawing itself, as shapes in a DrawList (no GL here): one frame of a run, and
// the paper-style figure.
#include "draw_list.h"
#include "renderer.h"

namespace sidestep::render {

void paint_frame(DrawList& out, const FrameInput& in, const Viewport& vp, const Camera& cam);
void paint_figure(DrawList& out, const FigureInput& in, const Viewport& vp);

// A dashed line between the aircraft of each pair whose opinions are active in
// `frame`. Returns whether it drew any.
struct DashStyle {
  float width, dash, gap;  // px
  std::uint8_t alpha;
};
bool paint_pair_lines(DrawList& out, const Recording& rec, std::size_t frame, const Viewport& vp,
                      const Camera& cam, DashStyle style);

}  // namespace sidestep::render
