#include "file_browser.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace sidestep::editor {

namespace fs = std::filesystem;

std::vector<std::string> wanted_extensions(BrowsePurpose p) {
  switch (p) {
    case BrowsePurpose::screenshot: return {".png"};
    case BrowsePurpose::export_video: return {".mp4", ".png"};
    default: return {".toml"};
  }
}

FolderListing list_folder(const std::string& folder, const std::vector<std::string>& extensions) {
  FolderListing out;
  std::error_code ec;
  fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    out.error = folder + ": " + ec.message();
    return out;
  }
  for (const fs::directory_entry& entry : it) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code type_ec;
    if (entry.is_directory(type_ec)) {
      out.folders.push_back(name);
    } else if (std::find(extensions.begin(), extensions.end(), entry.path().extension().string()) !=
               extensions.end()) {
      out.files.push_back(name);
    }
  }
  std::sort(out.folders.begin(), out.folders.end());
  std::sort(out.files.begin(), out.files.end());
  return out;
}

namespace {

fs::path expanded(const std::string& text) {
  if (text.rfind("~/", 0) == 0)
    if (const char* home = std::getenv("HOME")) return fs::path(home) / text.substr(2);
  return text;
}

}  // namespace

void start_browsing(FileBrowser& b, BrowsePurpose p, const std::string& folder, const std::string& name) {
  b.purpose = p;
  b.name = name;
  b.replace.clear();
  b.focus_name = true;
  std::error_code ec;
  b.folder.clear();
  enter_folder(b, folder.empty() ? fs::current_path(ec).string() : folder);
}

void enter_folder(FileBrowser& b, const std::string& folder) {
  std::error_code ec;
  fs::path p = expanded(folder);
  if (p.is_relative()) p = fs::path(b.folder.empty() ? fs::current_path(ec) : fs::path(b.folder)) / p;
  p = fs::weakly_canonical(p, ec);
  if (ec) p = fs::absolute(expanded(folder), ec);
  b.folder = p.string();
  b.listing = list_folder(b.folder, wanted_extensions(b.purpose));
  b.replace.clear();
  b.clicked.clear();
}

std::string chosen_path(const FileBrowser& b) {
  if (b.name.empty()) return "";
  const fs::path p = expanded(b.name);
  return (p.is_absolute() ? p : fs::path(b.folder) / p).lexically_normal().string();
}

std::string file_name_like(const std::string& path, const std::string& fallback, const std::string& extension) {
  const std::string stem = path.empty() ? "" : fs::path(path).stem().string();
  return (stem.empty() ? fallback : stem) + extension;
}

}  // namespace sidestep::editor
