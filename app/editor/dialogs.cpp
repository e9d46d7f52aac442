// The menu bar and the modal dialogs: errors and notices, "save changes?"; the file
// browser is in file_dialog.cpp.
#include <algorithm>
#include <cstdio>
#include <string>

#include "editing.h"
#include "imgui.h"
#include "panels.h"
#include "ui_marks.h"

namespace sidestep::editor {

namespace {

bool key_pressed(ImGuiKey key) { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), false); }

float button_width(const EditorState& e) { return 120.0f * e.ui_scale; }

void error_popup(EditorState& e) {
  Dialogs& d = e.dialogs;
  if (d.error.empty()) return;
  const std::string id = d.error_title + "###message";
  if (!d.error_opened) {
    ImGui::OpenPopup(id.c_str());
    d.error_opened = true;
  }
  ImGui::SetNextWindowSizeConstraints(ImVec2(380 * e.ui_scale, 0), ImVec2(800 * e.ui_scale, 640 * e.ui_scale));
  if (ImGui::BeginPopupModal(id.c_str(), nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(780 * e.ui_scale);
    ImGui::TextUnformatted(d.error.c_str());
    ImGui::PopTextWrapPos();
    const bool ok = ImGui::Button("OK", ImVec2(button_width(e), 0));
    mark_item("OK");
    if (ok || key_pressed(ImGuiKey_Enter) || key_pressed(ImGuiKey_Escape)) {
      d.error.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

void unsaved_popup(EditorState& e) {
  Dialogs& d = e.dialogs;
  if (d.ask_unsaved && !ImGui::IsPopupOpen("Unsaved changes")) ImGui::OpenPopup("Unsaved changes");
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  const char* what = d.pending == PendingAction::quit ? "quitting" : "continuing";
  ImGui::Text("%s has unsaved changes. Save them before %s?",
              e.doc.path.empty() ? "This new scenario" : e.doc.path.c_str(), what);
  const ImVec2 size(button_width(e), 0);
  const bool save_pressed = ImGui::Button("Save", size);
  mark_item("Save");
  ImGui::SameLine();
  const bool discard = ImGui::Button("Discard changes", ImVec2(size.x * 1.3f, 0));
  mark_item("Discard changes");
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel", size) || key_pressed(ImGuiKey_Escape);
  mark_item("Cancel");
  if (save_pressed) {
    ImGui::CloseCurrentPopup();
    d.ask_unsaved = false;
    if (e.doc.path.empty()) {
      browse_for(e, BrowsePurpose::save_as);  // the pending action waits for the save as
    } else {
      save(e, "");
      if (!is_dirty(e.doc)) perform_pending(e);
    }
  } else if (discard) {
    ImGui::CloseCurrentPopup();
    perform_pending(e);
  } else if (cancel) {
    ImGui::CloseCurrentPopup();
    d.ask_unsaved = false;
    d.pending = PendingAction::none;
  }
  ImGui::EndPopup();
}

// A menu item that scripts can find as "MENU>ITEM".
bool menu_item(const char* menu, const char* label, const char* shortcut, bool enabled = true,
               bool* selected = nullptr) {
  const bool chosen = selected ? ImGui::MenuItem(label, shortcut, selected, enabled)
                               : ImGui::MenuItem(label, shortcut, false, enabled);
  mark_item(std::string(menu) + ">" + label);
  return chosen;
}

bool begin_menu(EditorState& e, const char* name) {
  const bool open = ImGui::BeginMenu(name);
  mark_item(name);
  if (!open) return false;
  // Esc (or a shortcut) closes the menu: ImGui 1.86 does not without keyboard navigation.
  if (e.close_menus) ImGui::CloseCurrentPopup();
  else e.menu_open = true;
  return true;
}

void export_progress_bar(EditorState& e) {
  const ExportProgress p = export_progress(e.video);
  char text[160];
  if (p.total <= 0)
    std::snprintf(text, sizeof text, "export: simulating... %.0f s", p.elapsed);
  else if (p.remaining < 0)
    std::snprintf(text, sizeof text, "export: frame %ld/%ld", p.done, p.total);
  else
    std::snprintf(text, sizeof text, "export: frame %ld/%ld, %.0f s left", p.done, p.total, p.remaining);
  const float fraction = p.total > 0 ? static_cast<float>(p.done) / static_cast<float>(p.total) : 0.0f;
  ImGui::ProgressBar(fraction, ImVec2(300 * e.ui_scale, 0), text);
  mark_item("export progress");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("writing %s", e.video.out.c_str());
  ImGui::SameLine();
  if (ImGui::SmallButton("Cancel export")) cancel_video_export(e.video);
  mark_item("Cancel export");
}

}  // namespace

void draw_menu_bar(EditorState& e) {
  e.menu_open = false;
  if (!ImGui::BeginMainMenuBar()) return;
  if (begin_menu(e, "File")) {
    if (menu_item("File", "New", "Ctrl+N")) request_new(e);
    if (menu_item("File", "Open...", "Ctrl+O")) browse_for(e, BrowsePurpose::open);
    if (ImGui::BeginMenu("Open recent", !e.recent.paths.empty())) {
      for (const std::string& p : e.recent.paths)
        if (menu_item("Open recent", p.c_str(), nullptr)) request_open(e, p);
      ImGui::EndMenu();
    }
    mark_item("File>Open recent");
    if (menu_item("File", "Save", "Ctrl+S")) save(e, "");
    if (menu_item("File", "Save as...", "Ctrl+Shift+S")) browse_for(e, BrowsePurpose::save_as);
    ImGui::Separator();
    if (menu_item("File", "Export video...", "Ctrl+E", !e.video.running)) browse_for(e, BrowsePurpose::export_video);
    if (menu_item("File", "Save screenshot...", "F12")) browse_for(e, BrowsePurpose::screenshot);
    ImGui::Separator();
    if (menu_item("File", "Quit", "Ctrl+Q")) request_quit(e);
    ImGui::EndMenu();
  }
  if (begin_menu(e, "Edit")) {
    if (menu_item("Edit", "Undo", "Ctrl+Z", can_undo(e.doc))) undo(e.doc), clamp_selection(e);
    if (menu_item("Edit", "Redo", "Ctrl+Y", can_redo(e.doc))) redo(e.doc), clamp_selection(e);
    ImGui::Separator();
    if (menu_item("Edit", "Add aircraft", "A")) e.map.tool = Tool::add_aircraft;
    if (menu_item("Edit", "Duplicate", "Ctrl+D", e.selected >= 0)) duplicate_selected(e);
    if (menu_item("Edit", "Delete", "Del", e.selected >= 0)) delete_selected(e);
    ImGui::Separator();
    if (menu_item("Edit", "Clear moved aircraft", nullptr, !e.doc.moves.empty()) && clear_moves(e.doc))
      set_status(e, "moves cleared: the run follows the scenario alone (Ctrl+Z brings them back)");
    ImGui::EndMenu();
  }
  if (begin_menu(e, "View")) {
    if (menu_item("View", "Fit scenario", "F")) e.options.fit_requested = true;
    menu_item("View", "Ghost run (filter only)", "G", true, &e.options.show_ghost);
    menu_item("View", "Plots", nullptr, true, &e.options.show_plots);
    menu_item("View", "Legend", nullptr, true, &e.options.show_legend);
    menu_item("View", "Trails", nullptr, true, &e.options.show_trails);
    menu_item("View", "Snap to grid", nullptr, true, &e.map.snap);
    ImGui::Separator();
    menu_item("View", "Keys and mouse", "F1", true, &e.options.show_help);
    ImGui::EndMenu();
  }
  e.close_menus = false;
  // Where we are, on the right: the file, unsaved mark, what just happened, frame time.
  const std::string title = (e.doc.path.empty() ? std::string("(new scenario)") : e.doc.path) +
                            (is_dirty(e.doc) ? "  * unsaved" : "");
  ImGui::SameLine(0, 30 * e.ui_scale);
  ImGui::TextUnformatted(title.c_str());
  mark_item("title");
  if (e.video.running) {
    ImGui::SameLine(0, 30 * e.ui_scale);
    export_progress_bar(e);
  } else if (const std::string status = shown_status(e); !status.empty()) {
    ImGui::SameLine(0, 30 * e.ui_scale);
    ImGui::TextDisabled("%s", status.c_str());
    mark_item("status");
  }
  char fps[48];
  std::snprintf(fps, sizeof fps, "%.1f ms/frame", e.frame_ms);
  ImGui::SameLine(std::max(ImGui::GetCursorPosX() + 20, ImGui::GetWindowWidth() - ImGui::CalcTextSize(fps).x - 16));
  ImGui::TextDisabled("%s", fps);
  ImGui::EndMainMenuBar();
}

void draw_dialogs(EditorState& e) {
  unsaved_popup(e);
  draw_file_dialog(e);
  error_popup(e);  // last: it shows above the others
}

}  // namespace sidestep::editor
