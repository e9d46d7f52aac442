#pragma once
// The files opened or saved lately, newest first, kept between sessions in
// $XDG_CONFIG_HOME/sidestep/recent-files (default ~/.config), one absolute path a line.
#include <string>
#include <vector>

namespace sidestep::editor {

inline constexpr std::size_t kMaxRecent = 10;

struct RecentFiles {
  std::vector<std::string> paths;  // absolute, newest first
  std::string store;               // the file they are kept in; "" : not kept
};

// The default store (from XDG_CONFIG_HOME or HOME); "" when neither is set.
std::string default_recent_store();
// Reads the list (a missing or unreadable store is an empty list).
RecentFiles load_recent(const std::string& store);
// Puts path first (absolute), drops the oldest beyond kMaxRecent, writes the store
// atomically; returns "" or why it could not be written (the list in memory is kept).
std::string remember(RecentFiles& r, const std::string& path);

}  // namespace sidestep::editor
