#pragma once
// Mouse and wheel on the map: select, drag starts and targets, move an aircraft in
// flight, add aircraft, pan, zoom. Called only with input that ImGui did not claim
// (io.WantCaptureMouse).
#include "editor_state.h"

namespace sidestep::editor {

struct MapHit {
  int aircraft = -1;
  DragKind kind = DragKind::none;  // start or target handle, or aircraft: the one flying
};

// The handle or aircraft under the screen point, within a few pixels.
MapHit hit_test(const EditorState& e, ScreenPoint p);
// Where aircraft i is drawn at the moment shown (m); false before any run.
bool shown_position(const EditorState& e, std::size_t i, Vec2& out);

void handle_map_mouse(EditorState& e);

}  // namespace sidestep::editor
