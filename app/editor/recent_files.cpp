#include "recent_files.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/scenario_io.h"

namespace sidestep::editor {

namespace fs = std::filesystem;

std::string default_recent_store() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  fs::path dir;
  if (xdg && *xdg) dir = xdg;
  else if (home && *home) dir = fs::path(home) / ".config";
  else return "";
  return (dir / "sidestep" / "recent-files").string();
}

RecentFiles load_recent(const std::string& store) {
  RecentFiles r;
  r.store = store;
  std::ifstream in(store);
  for (std::string line; std::getline(in, line) && r.paths.size() < kMaxRecent;)
    if (!line.empty() && std::find(r.paths.begin(), r.paths.end(), line) == r.paths.end())
      r.paths.push_back(line);
  return r;
}

std::string remember(RecentFiles& r, const std::string& path) {
  std::error_code ec;
  const std::string full = fs::weakly_canonical(fs::absolute(path, ec), ec).string();
  std::erase(r.paths, full);
  r.paths.insert(r.paths.begin(), full);
  if (r.paths.size() > kMaxRecent) r.paths.resize(kMaxRecent);
  if (r.store.empty()) return "";
  fs::create_directories(fs::path(r.store).parent_path(), ec);
  std::string text;
  for (const std::string& p : r.paths) text += p + "\n";
  return write_file_atomically(r.store, text);
}

}  // namespace sidestep::editor
