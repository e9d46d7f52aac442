#pragma once
// The map: the scenario and its live and ghost runs drawn by the project's renderer
// (render/, the same drawing code as `sidestep render`), then the editing overlays
// (selected handles, an aircraft being moved or added, hints, the cursor's
// coordinates) with ImGui's background list.
#include "editor_state.h"
#include "render/renderer.h"

namespace sidestep::editor {

// The renderer's camera: its pixels are ui_scale window pixels each.
render::Camera camera_of(const MapView& v, float ui_scale);
// The renderer's options for the map, and the map area given the window layout: the
// world maps to the renderer's scene viewport inside it.
render::DrawOptions map_draw_options(const EditorState& e);
void set_map_area(EditorState& e, const render::FontAtlas& font, float left, float top,
                  float width, float height);

// GL: call after ImGui::Render and before ImGui's draw data is rendered on top.
// framebuffer_scale: framebuffer pixels per window pixel (2 on a macOS Retina screen).
void draw_map(const EditorState& e, render::Renderer& r, int framebuffer_width,
              int framebuffer_height, float framebuffer_scale);
// ImGui: call while building the frame.
void draw_map_overlays(const EditorState& e);

}  // namespace sidestep::editor
