#pragma once
// The drawing itself, as shapes in a DrawList (no GL here): one frame of a run, and
// the paper-style figure.
#include "draw_list.h"
#include "renderer.h"

namespace sidestep::render {

void paint_frame(DrawList& out, const FrameInput& in, const Viewport& vp, const Camera& cam);
void paint_figure(DrawList& out, const FigureInput& in, const Viewport& vp);

}  // namespace sidestep::render
