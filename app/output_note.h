#pragma once
// "sidestep CMD: wrote FILE (what)": one line on stderr for every file a command has
// written, so that stdout stays the summary (or the JSON, with '-'). Every command that
// writes files says so through here, after the file is in place.
#include <string>

namespace sidestep::app {

// Nothing for '-' (standard output) or when quiet (--quiet).
void note_written(const std::string& command, const std::string& path, const std::string& what,
                  bool quiet);

}  // namespace sidestep::app
