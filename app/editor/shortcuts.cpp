#include "shortcuts.h"

#define GLFW_INCLUDE_NONE  // only the key codes
#include <GLFW/glfw3.h>

#include "editing.h"
#include "imgui.h"

namespace sidestep::editor {

void handle_shortcuts(EditorState& e) {
  const ImGuiIO& io = ImGui::GetIO();
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  // Ctrl shortcuts work everywhere but in a text field; plain keys only on the map.
  if (io.WantTextInput || ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId)) return;
  if (io.KeyCtrl) {
    if (pressed(GLFW_KEY_S) && io.KeyShift) e.dialogs.ask_save_as = true;
    if (pressed(GLFW_KEY_S) && !io.KeyShift) save(e, "");
    if (pressed(GLFW_KEY_O)) e.dialogs.ask_open = true;
    if (pressed(GLFW_KEY_N)) request_new(e);
    if (pressed(GLFW_KEY_Q)) request_quit(e);
    if (pressed(GLFW_KEY_E) && !e.video.running) e.dialogs.ask_export = true;
    if (pressed(GLFW_KEY_Z) && !io.KeyShift) undo(e.doc);
    if ((pressed(GLFW_KEY_Z) && io.KeyShift) || pressed(GLFW_KEY_Y)) redo(e.doc);
    clamp_selection(e);
    if (pressed(GLFW_KEY_D)) duplicate_selected(e);
    return;
  }
  if (io.WantCaptureKeyboard) return;
  if (pressed(GLFW_KEY_SPACE)) set_playing(e.run, !e.run.playing);
  if (pressed(GLFW_KEY_PERIOD)) e.run.playing = false, step_once(e.run);
  if (pressed(GLFW_KEY_R)) restart(e.run);
  if (pressed(GLFW_KEY_A)) e.map.tool = Tool::add_aircraft;
  if (pressed(GLFW_KEY_F)) e.options.fit_requested = true;
  if (pressed(GLFW_KEY_G)) e.options.show_ghost = !e.options.show_ghost;
  if (pressed(GLFW_KEY_DELETE) || pressed(GLFW_KEY_BACKSPACE)) delete_selected(e);
  if (pressed(GLFW_KEY_ESCAPE)) {
    e.map.tool = Tool::select;
    e.map.pending_start.reset();
    e.selected = -1;
    e.status.clear();
  }
}

}  // namespace sidestep::editor
