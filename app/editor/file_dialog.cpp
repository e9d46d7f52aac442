// The file browser dialog for Open, Save as, Export video and Save screenshot: the
// folder's sub-folders and files (click a folder to enter it, click a file to pick it,
// double-click to take it), recent files, and the name field (Enter takes it; a
// folder typed there is entered). Saving over an existing file asks first.
#include <cstdio>
#include <filesystem>
#include <string>

#include "editing.h"
#include "imgui.h"
#include "imgui_stdlib.h"
#include "panels.h"
#include "ui_marks.h"

namespace sidestep::editor {

namespace {

namespace fs = std::filesystem;

const char* title_of(BrowsePurpose p) {
  switch (p) {
    case BrowsePurpose::open: return "Open scenario";
    case BrowsePurpose::save_as: return "Save scenario as";
    case BrowsePurpose::export_video: return "Export video";
    case BrowsePurpose::screenshot: return "Save screenshot";
    case BrowsePurpose::none: break;
  }
  return "";
}

const char* ok_label(BrowsePurpose p) {
  switch (p) {
    case BrowsePurpose::open: return "Open";
    case BrowsePurpose::export_video: return "Export";
    default: return "Save";
  }
}

bool key_pressed(ImGuiKey key) { return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), false); }

void append_utf8(std::string& out, unsigned c) {
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
}

// Takes the field's path: enters a folder, asks before replacing a file, else acts.
void take(EditorState& e) {
  FileBrowser& b = e.dialogs.browser;
  const std::string path = chosen_path(b);
  if (path.empty()) return;
  std::error_code ec;
  const bool folder_kind = b.purpose == BrowsePurpose::export_video && fs::path(path).extension().empty();
  if (fs::is_directory(path, ec) && !folder_kind) {
    enter_folder(b, path);
    b.name.clear();
    return;
  }
  const bool saving = b.purpose != BrowsePurpose::open;
  if (saving && fs::exists(path, ec) && b.replace != path) {
    b.replace = path;  // asked: a second Save replaces it
    return;
  }
  ImGui::CloseCurrentPopup();
  act_on_chosen(e, path);
}

void folder_list(EditorState& e, float height) {
  FileBrowser& b = e.dialogs.browser;
  ImGui::BeginChild("##files", ImVec2(0, height), true);
  std::string enter;
  if (ImGui::Selectable("..  (up)", false, ImGuiSelectableFlags_DontClosePopups)) enter = "..";
  mark_item("..");
  for (const std::string& f : b.listing.folders) {
    if (ImGui::Selectable((f + "/").c_str(), false, ImGuiSelectableFlags_DontClosePopups)) enter = f;
    mark_item(f + "/");
  }
  for (const std::string& f : b.listing.files) {
    const bool picked = b.name == f;
    if (ImGui::Selectable(f.c_str(), picked,
                          ImGuiSelectableFlags_DontClosePopups | ImGuiSelectableFlags_AllowDoubleClick)) {
      // The first click of a double-click must have been on this file too (not on the
      // folder that was here before it was entered).
      const bool twice = ImGui::IsMouseDoubleClicked(0) && b.clicked == f;
      b.name = b.clicked = f;
      b.replace.clear();
      if (twice) take(e);
    }
    mark_item(f);
  }
  if (!b.listing.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.45f, 1), "%s", b.listing.error.c_str());
  else if (b.listing.folders.empty() && b.listing.files.empty()) ImGui::TextDisabled("(nothing to show here)");
  ImGui::EndChild();
  if (!enter.empty()) enter_folder(b, enter);
}

void recent_list(EditorState& e, float height) {
  FileBrowser& b = e.dialogs.browser;
  ImGui::BeginChild("##recent", ImVec2(0, height), true);
  ImGui::TextDisabled("Recent");
  if (e.recent.paths.empty()) ImGui::TextDisabled("(none yet)");
  for (const std::string& p : e.recent.paths) {
    const std::string label = fs::path(p).filename().string() + "   in " +
                              fs::path(p).parent_path().filename().string() + "/##" + p;
    if (ImGui::Selectable(label.c_str(), b.name == p,
                          ImGuiSelectableFlags_DontClosePopups | ImGuiSelectableFlags_AllowDoubleClick)) {
      const bool twice = ImGui::IsMouseDoubleClicked(0) && b.clicked == p;
      b.name = b.clicked = p;
      b.replace.clear();
      if (twice) take(e);
    }
    mark_item("recent " + fs::path(p).filename().string());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.c_str());

  }
  ImGui::EndChild();
}

}  // namespace

void draw_file_dialog(EditorState& e) {
  FileBrowser& b = e.dialogs.browser;
  if (b.purpose == BrowsePurpose::none) return;
  const std::string id = std::string(title_of(b.purpose)) + "###browser";
  if (!ImGui::IsPopupOpen(id.c_str())) ImGui::OpenPopup(id.c_str());
  const float s = e.ui_scale;
  ImGui::SetNextWindowSize(ImVec2(720 * s, 0), ImGuiCond_Always);
  if (!ImGui::BeginPopupModal(id.c_str(), nullptr, ImGuiWindowFlags_NoResize)) return;
  ImGui::TextDisabled("in");
  ImGui::SameLine();
  ImGui::TextUnformatted(b.folder.c_str());
  mark_item("folder");

  const float list_height = 300 * s;
  const bool with_recent = b.purpose == BrowsePurpose::open || b.purpose == BrowsePurpose::save_as;
  if (with_recent) {
    ImGui::Columns(2, "##browser", false);
    ImGui::SetColumnWidth(0, 470 * s);
  }
  folder_list(e, list_height);
  if (with_recent) {
    ImGui::NextColumn();
    recent_list(e, list_height);
    ImGui::Columns(1);
  }

  ImGui::TextUnformatted(b.purpose == BrowsePurpose::export_video
                             ? "File (.mp4 video, .png last frame, or a folder for PNG frames):"
                             : "File name or path:");
  ImGui::SetNextItemWidth(-1);
  if (b.focus_name) {
    // The field gets the keyboard a frame or two after the dialog opens: what is typed
    // before that goes into it all the same.
    ImGuiIO& io = ImGui::GetIO();
    for (ImWchar c : io.InputQueueCharacters) append_utf8(b.name, c);
    io.InputQueueCharacters.resize(0);
    ImGui::SetKeyboardFocusHere();
  }
  if (ImGui::InputText("##name", &b.name)) b.replace.clear();
  if (ImGui::IsItemActive()) b.focus_name = false;
  mark_item("file name");
  if (b.purpose == BrowsePurpose::export_video) {
    ImGui::Checkbox("compare filter only vs opinions, side by side", &b.compare);
    mark_item("compare");
    static constexpr int kSizes[][2] = {{640, 360}, {1280, 720}, {1920, 1080}};
    char current[32];
    std::snprintf(current, sizeof current, "%dx%d", b.width, b.height);
    ImGui::SetNextItemWidth(160 * s);
    if (ImGui::BeginCombo("video size", current)) {
      for (const auto& size : kSizes) {
        char text[32];
        std::snprintf(text, sizeof text, "%dx%d", size[0], size[1]);
        if (ImGui::Selectable(text, size[0] == b.width)) b.width = size[0], b.height = size[1];
        mark_item(std::string("size ") + text);
      }
      ImGui::EndCombo();
    }
    mark_item("video size");
  }
  if (!b.replace.empty())
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1), "%s exists. Press %s again to replace it.",
                       fs::path(b.replace).filename().string().c_str(), ok_label(b.purpose));

  const ImVec2 size(120 * s, 0);
  const bool ok = ImGui::Button(ok_label(b.purpose), size);
  mark_item(ok_label(b.purpose));
  ImGui::SameLine();
  const bool cancel = ImGui::Button("Cancel", size);
  mark_item("Cancel");
  if (ok || key_pressed(ImGuiKey_Enter) || key_pressed(ImGuiKey_KeyPadEnter)) {
    take(e);
  } else if (cancel || key_pressed(ImGuiKey_Escape)) {
    b.purpose = BrowsePurpose::none;
    e.dialogs.pending = PendingAction::none;  // e.g. the save as that a Quit waited for
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace sidestep::editor
