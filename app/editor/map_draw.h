#pragma once
// Drawing the map: the scenario, the live run and its ghost, and the editing overlays
// (selection, handles, the aircraft being added).
#include "editor_state.h"

namespace sidestep::editor {

void draw_map(const EditorState& e);

}  // namespace sidestep::editor
