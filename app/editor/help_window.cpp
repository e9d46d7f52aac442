// F1: the keys and the mouse, in a window that Esc (or F1 again) closes.
#include "imgui.h"
#include "panels.h"
#include "ui_marks.h"

namespace sidestep::editor {

void draw_help(EditorState& e) {
  if (!e.options.show_help) return;
  ImGui::SetNextWindowPos(ImVec2(440 * e.ui_scale, 80 * e.ui_scale), ImGuiCond_Appearing);
  if (ImGui::Begin("Keys and mouse (F1, Esc closes)", &e.options.show_help, ImGuiWindowFlags_AlwaysAutoResize)) {
    mark_item("help");
    ImGui::TextUnformatted(
        "Map\n"
        "  click               select an aircraft, its start (circle) or target (square)\n"
        "  drag a start/target move it (a start restarts the run)\n"
        "  drag a flying one   put it elsewhere: the run goes on from there (Ctrl+Z undoes)\n"
        "  drag empty space    pan (also right or middle drag); wheel: zoom at the cursor\n"
        "  A                   add aircraft: click a start, then its target; repeat; Esc stops\n"
        "  clicks land on round numbers at the current zoom (bottom left: the cursor's x, y)\n"
        "\n"
        "Run\n"
        "  Space  play / pause (at the end: replay)   .  one step   R  restart at t = 0\n"
        "  G      ghost run (filter only)             F  fit the view\n"
        "  timeline: drag to look back; Play replays from there, an edit continues from there\n"
        "\n"
        "Edit and files\n"
        "  Del delete   Ctrl+D duplicate   Ctrl+Z undo   Ctrl+Y or Ctrl+Shift+Z redo\n"
        "  Ctrl+N new   Ctrl+O open   Ctrl+S save   Ctrl+Shift+S save as   Ctrl+Q quit\n"
        "  Ctrl+E export video   F12 save a screenshot   drop a .toml on the window: open it\n"
        "  Esc    close a menu, this help, the add tool, then the selection\n"
        "\n"
        "Editing while running: moving a start, an initial heading, adding or deleting an\n"
        "aircraft, dt or the seed restart the run; any other change continues from the\n"
        "moment shown.");
  }
  ImGui::End();
}

}  // namespace sidestep::editor
