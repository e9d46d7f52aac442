#pragma once
// The map: the scenario and its live and ghost runs drawn by the project's renderer
// (render/, the same drawing code as `sidestep render`), then the editing overlays
// (selected handles, the aircraft being added, hints) with ImGui's background list.
#include "editor_state.h"
#include "render/renderer.h"

namespace sidestep::editor {

render::Camera camera_of(const MapView& v);
render::Viewport viewport_of(const MapView& v);

// GL: call after ImGui::Render and before ImGui's draw data is rendered on top.
void draw_map(const EditorState& e, render::Renderer& r, int framebuffer_width,
              int framebuffer_height);
// ImGui: call while building the frame.
void draw_map_overlays(const EditorState& e);

}  // namespace sidestep::editor
