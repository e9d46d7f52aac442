#pragma once
// The model behind the Open, Save as, Export video and Save screenshot dialogs: a
// folder, its sub-folders and its files of the wanted kind, and the name typed. No
// ImGui here (file_dialog.cpp draws it).
#include <string>
#include <vector>

namespace sidestep::editor {

enum class BrowsePurpose { none, open, save_as, export_video, screenshot };

struct FolderListing {
  std::vector<std::string> folders;  // names, sorted, hidden ones left out
  std::vector<std::string> files;    // names with a wanted extension, sorted
  std::string error;                 // the folder could not be read
};

struct FileBrowser {
  BrowsePurpose purpose = BrowsePurpose::none;  // none: closed
  std::string folder;      // absolute
  std::string name;        // the field: a name in folder, or a path of its own
  FolderListing listing;
  std::string replace;     // an existing file the user was asked about (save kinds)
  bool compare = true;     // export: filter only vs opinions side by side
  int width = 1280, height = 720;  // export: px
  bool focus_name = false; // put the keyboard in the field on the next frame
  std::string clicked;     // the entry clicked last: a double-click counts only on it
};

// ".toml" for open and save as, ".png" for screenshots, ".mp4" and ".png" for video.
std::vector<std::string> wanted_extensions(BrowsePurpose p);
FolderListing list_folder(const std::string& folder, const std::vector<std::string>& extensions);
// Opens the browser in folder (made absolute; "" = the current directory) with a name.
void start_browsing(FileBrowser& b, BrowsePurpose p, const std::string& folder, const std::string& name);
// Shows another folder (relative to the current one; ".." goes up).
void enter_folder(FileBrowser& b, const std::string& folder);
// The path the field names: itself when absolute (or ~/...), else inside the folder.
std::string chosen_path(const FileBrowser& b);
// "scenarios/symmetric.toml" -> "symmetric" + extension; "" -> fallback + extension.
std::string file_name_like(const std::string& path, const std::string& fallback, const std::string& extension);

}  // namespace sidestep::editor
