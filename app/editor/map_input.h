#pragma once
// Mouse and wheel on the map: select, drag starts and targets, add aircraft, pan,
// zoom. Called only with input that ImGui did not claim (io.WantCaptureMouse).
#include "editor_state.h"

namespace sidestep::editor {

struct MapHit {
  int aircraft = -1;
  DragKind kind = DragKind::none;  // start or target handle; none: the aircraft itself
};

// The handle or aircraft under the screen point, within a few pixels.
MapHit hit_test(const EditorState& e, ScreenPoint p);

void handle_map_mouse(EditorState& e);

}  // namespace sidestep::editor
