#include "output_note.h"

#include <cstdio>

namespace sidestep::app {

void note_written(const std::string& command, const std::string& path, const std::string& what,
                  bool quiet) {
  if (quiet || path == "-") return;
  std::fprintf(stderr, "sidestep %s: wrote %s%s%s%s\n", command.c_str(), path.c_str(),
               what.empty() ? "" : " (", what.c_str(), what.empty() ? "" : ")");
}

}  // namespace sidestep::app
