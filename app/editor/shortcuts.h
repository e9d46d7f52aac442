#pragma once
// Keyboard shortcuts (GLFW key codes through ImGui's io.KeysDown, ImGui 1.86).
#include "editor_state.h"

namespace sidestep::editor {

void handle_shortcuts(EditorState& e);

}  // namespace sidestep::editor
