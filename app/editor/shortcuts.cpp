#include "shortcuts.h"

#define GLFW_INCLUDE_NONE  // only the key codes
#include <GLFW/glfw3.h>

#include "editing.h"
#include "imgui.h"

namespace sidestep::editor {

namespace {

// Esc backs out of one thing at a time: an open menu, the help, the add tool, the
// selection.
void escape(EditorState& e) {
  if (e.menu_open) {
    e.close_menus = true;
  } else if (e.options.show_help) {
    e.options.show_help = false;
  } else if (e.map.tool != Tool::select || e.map.pending_start) {
    e.map.tool = Tool::select;
    e.map.pending_start.reset();
    set_status(e, "");
  } else {
    e.selected = -1;
    set_status(e, "");
  }
}

}  // namespace

void handle_shortcuts(EditorState& e) {
  const ImGuiIO& io = ImGui::GetIO();
  bool any = false;  // a shortcut was taken (it closes an open menu)
  auto pressed = [&any](int key) { return ImGui::IsKeyPressed(key, false) && (any = true); };
  // Dialogs take their own keys (Enter, Esc); a text field takes them all.
  if (modal_open(e) || io.WantTextInput) return;
  if (pressed(GLFW_KEY_ESCAPE)) {
    escape(e);
    return;
  }
  if (pressed(GLFW_KEY_F1)) e.options.show_help = !e.options.show_help;
  if (pressed(GLFW_KEY_F12)) browse_for(e, BrowsePurpose::screenshot);
  if (any && e.menu_open) e.close_menus = true;
  if (io.KeyCtrl) {
    if (pressed(GLFW_KEY_S) && io.KeyShift) browse_for(e, BrowsePurpose::save_as);
    if (pressed(GLFW_KEY_S) && !io.KeyShift) save(e, "");
    if (pressed(GLFW_KEY_O)) browse_for(e, BrowsePurpose::open);
    if (pressed(GLFW_KEY_N)) request_new(e);
    if (pressed(GLFW_KEY_Q)) request_quit(e);
    if (pressed(GLFW_KEY_E) && !e.video.running) browse_for(e, BrowsePurpose::export_video);
    if (pressed(GLFW_KEY_Z) && !io.KeyShift) undo(e.doc);
    if ((pressed(GLFW_KEY_Z) && io.KeyShift) || pressed(GLFW_KEY_Y)) redo(e.doc);
    clamp_selection(e);
    if (pressed(GLFW_KEY_D)) duplicate_selected(e);
    if (any && e.menu_open) e.close_menus = true;
    return;
  }
  if (io.WantCaptureKeyboard || e.menu_open) return;
  if (pressed(GLFW_KEY_SPACE)) set_playing(e.run, !e.run.playing);
  if (pressed(GLFW_KEY_PERIOD)) e.run.playing = false, step_once(e.run);
  if (pressed(GLFW_KEY_R)) restart(e.run);
  if (pressed(GLFW_KEY_A)) e.map.tool = Tool::add_aircraft;
  if (pressed(GLFW_KEY_F)) e.options.fit_requested = true;
  if (pressed(GLFW_KEY_G)) e.options.show_ghost = !e.options.show_ghost;
  if (pressed(GLFW_KEY_DELETE) || pressed(GLFW_KEY_BACKSPACE)) delete_selected(e);
}

}  // namespace sidestep::editor
