// The menu bar and the modal dialogs: errors, "save changes?", open, save as, export.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "editing.h"
#include "imgui.h"
#include "imgui_stdlib.h"
#include "panels.h"

namespace sidestep::editor {

namespace {

void copy_to(char (&buffer)[1024], const std::string& text) {
  std::snprintf(buffer, sizeof buffer, "%s", text.c_str());
}

std::string stem_or(const std::string& path, const std::string& fallback) {
  return path.empty() ? fallback : std::filesystem::path(path).replace_extension("").string();
}

// The .toml files beside the current one, to pick from instead of typing.
void file_suggestions(const std::string& near, char (&buffer)[1024]) {
  std::error_code ec;
  const std::filesystem::path dir =
      near.empty() ? std::filesystem::current_path(ec) : std::filesystem::path(near).parent_path();
  if (ec) return;
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir.empty() ? "." : dir, ec))
    if (entry.path().extension() == ".toml") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  if (files.empty()) return;
  ImGui::TextDisabled("in %s:", dir.empty() ? "." : dir.string().c_str());
  for (const std::string& f : files)
    if (ImGui::Selectable(std::filesystem::path(f).filename().string().c_str())) copy_to(buffer, f);
}

bool buttons_ok_cancel(const char* ok, bool& cancelled) {
  const bool pressed = ImGui::Button(ok, ImVec2(110, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter));
  ImGui::SameLine();
  cancelled = ImGui::Button("Cancel", ImVec2(110, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
  return pressed;
}

void error_popup(EditorState& e) {
  if (e.dialogs.error.empty()) return;
  if (!e.dialogs.error_opened) {
    ImGui::OpenPopup("Error");
    e.dialogs.error_opened = true;
  }
  ImGui::SetNextWindowSizeConstraints(ImVec2(360, 0), ImVec2(760, 600));
  if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(740);
    ImGui::TextUnformatted(e.dialogs.error.c_str());
    ImGui::PopTextWrapPos();
    if (ImGui::Button("OK", ImVec2(110, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter)) ||
        ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
      e.dialogs.error.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

void unsaved_popup(EditorState& e) {
  if (e.dialogs.ask_unsaved && !ImGui::IsPopupOpen("Unsaved changes")) ImGui::OpenPopup("Unsaved changes");
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  const char* what = e.dialogs.pending == PendingAction::quit ? "quitting" : "continuing";
  ImGui::Text("%s has unsaved changes. Save them before %s?",
              e.doc.path.empty() ? "This new scenario" : e.doc.path.c_str(), what);
  if (ImGui::Button("Save", ImVec2(110, 0))) {
    ImGui::CloseCurrentPopup();
    e.dialogs.ask_unsaved = false;
    if (e.doc.path.empty()) {
      e.dialogs.ask_save_as = true;  // the pending action waits for the save as
    } else {
      save(e, "");
      if (!is_dirty(e.doc)) perform_pending(e);
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard changes", ImVec2(130, 0))) {
    ImGui::CloseCurrentPopup();
    perform_pending(e);
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(110, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
    ImGui::CloseCurrentPopup();
    e.dialogs.ask_unsaved = false;
    e.dialogs.pending = PendingAction::none;
  }
  ImGui::EndPopup();
}

void path_popup(EditorState& e, const char* title, bool& ask, const char* ok,
                void (*act)(EditorState&, const std::string&)) {
  if (ask && !ImGui::IsPopupOpen(title)) {
    ImGui::OpenPopup(title);
    copy_to(e.dialogs.path_buffer, e.doc.path.empty() ? "scenario.toml" : e.doc.path);
  }
  ImGui::SetNextWindowSize(ImVec2(560, 0));
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::TextUnformatted("File (TOML scenario):");
  ImGui::SetNextItemWidth(-1);
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  ImGui::InputText("##path", e.dialogs.path_buffer, sizeof e.dialogs.path_buffer);
  file_suggestions(e.doc.path, e.dialogs.path_buffer);
  bool cancelled = false;
  if (buttons_ok_cancel(ok, cancelled)) {
    ask = false;
    ImGui::CloseCurrentPopup();
    act(e, e.dialogs.path_buffer);
  } else if (cancelled) {
    ask = false;
    e.dialogs.pending = PendingAction::none;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void save_as_then_pending(EditorState& e, const std::string& path) {
  save(e, path);
  if (!is_dirty(e.doc) && e.dialogs.pending != PendingAction::none) perform_pending(e);
}

void export_popup(EditorState& e) {
  Dialogs& d = e.dialogs;
  if (d.ask_export && !ImGui::IsPopupOpen("Export video")) {
    ImGui::OpenPopup("Export video");
    copy_to(d.export_buffer, stem_or(e.doc.path, "scenario") + ".mp4");
  }
  ImGui::SetNextWindowSize(ImVec2(560, 0));
  if (!ImGui::BeginPopupModal("Export video", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::TextWrapped("Renders the current scenario (as edited, saved or not) with `sidestep render` "
                     "in the background: .mp4, .png, or a folder of PNG frames.");
  ImGui::SetNextItemWidth(-1);
  ImGui::InputText("##out", d.export_buffer, sizeof d.export_buffer);
  ImGui::Checkbox("compare filter only vs opinions, side by side", &d.export_compare);
  bool cancelled = false;
  if (buttons_ok_cancel("Export", cancelled)) {
    d.ask_export = false;
    ImGui::CloseCurrentPopup();
    if (std::string error = start_video_export(e.video, e.sidestep_binary, e.doc.scenario,
                                               d.export_buffer, d.export_compare);
        !error.empty())
      set_error(e, error);
    else
      e.status = std::string("exporting ") + d.export_buffer + " ...";
  } else if (cancelled) {
    d.ask_export = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace

void draw_menu_bar(EditorState& e) {
  if (!ImGui::BeginMainMenuBar()) return;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New", "Ctrl+N")) request_new(e);
    if (ImGui::MenuItem("Open...", "Ctrl+O")) e.dialogs.ask_open = true;
    if (ImGui::MenuItem("Save", "Ctrl+S")) save(e, "");
    if (ImGui::MenuItem("Save as...", "Ctrl+Shift+S")) e.dialogs.ask_save_as = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Export video...", "Ctrl+E", false, !e.video.running)) e.dialogs.ask_export = true;
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) request_quit(e);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, can_undo(e.doc))) undo(e.doc), clamp_selection(e);
    if (ImGui::MenuItem("Redo", "Ctrl+Y", false, can_redo(e.doc))) redo(e.doc), clamp_selection(e);
    ImGui::Separator();
    if (ImGui::MenuItem("Add aircraft", "A")) e.map.tool = Tool::add_aircraft;
    if (ImGui::MenuItem("Duplicate", "Ctrl+D", false, e.selected >= 0)) duplicate_selected(e);
    if (ImGui::MenuItem("Delete", "Del", false, e.selected >= 0)) delete_selected(e);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Fit scenario", "F")) e.options.fit_requested = true;
    ImGui::MenuItem("Ghost run (filter only)", "G", &e.options.show_ghost);
    ImGui::MenuItem("Plots", nullptr, &e.options.show_plots);
    ImGui::MenuItem("Legend", nullptr, &e.options.show_legend);
    ImGui::MenuItem("Trails", nullptr, &e.options.show_trails);
    ImGui::MenuItem("Snap to grid", nullptr, &e.map.snap);
    ImGui::EndMenu();
  }
  // Where we are, on the right: the file, unsaved mark, frame time.
  const std::string title = (e.doc.path.empty() ? std::string("(new scenario)") : e.doc.path) +
                            (is_dirty(e.doc) ? "  * unsaved" : "");
  ImGui::SameLine(0, 30);
  ImGui::TextUnformatted(title.c_str());
  if (!e.status.empty()) {
    ImGui::SameLine(0, 30);
    ImGui::TextDisabled("%s", e.status.c_str());
  }
  char fps[48];
  std::snprintf(fps, sizeof fps, "%.1f ms/frame", e.frame_ms);
  ImGui::SameLine(ImGui::GetWindowWidth() - ImGui::CalcTextSize(fps).x - 16);
  ImGui::TextDisabled("%s", fps);
  ImGui::EndMainMenuBar();
}

void draw_dialogs(EditorState& e) {
  unsaved_popup(e);
  path_popup(e, "Open scenario", e.dialogs.ask_open, "Open",
             [](EditorState& s, const std::string& p) { request_open(s, p); });
  path_popup(e, "Save scenario as", e.dialogs.ask_save_as, "Save", save_as_then_pending);
  export_popup(e);
  error_popup(e);  // last: it shows above the others
}

}  // namespace sidestep::editor
