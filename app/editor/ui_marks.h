#pragma once
// Where named widgets were drawn, so that a script can click "File" or drag "damping"
// wherever the layout put them: tests go through the same mouse path as a user, and do
// not break when a font size or a panel moves. Widgets record themselves with
// mark_item() after they are drawn; ImGui's io.UserData points at the frame's UiMarks.
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "camera.h"

namespace sidestep::editor {

struct MarkRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // px, window coordinates
};

struct UiMarks {
  std::map<std::string, MarkRect> drawing;  // this frame's, filled while drawing
  std::map<std::string, MarkRect> shown;    // the last complete frame's: what is on screen
};

// At the start of a frame: the last frame's marks become the ones on screen.
void begin_marks(UiMarks& m);
// Records the last ImGui item under its label (see mark_name), if it is visible.
void mark_item(std::string_view label);
// "ghost:  filter only##x" -> "ghost: filter only": no ImGui id suffix, single spaces, trimmed.
std::string mark_name(std::string_view label);
// The centre of a mark on screen.
std::optional<ScreenPoint> find_mark(const UiMarks& m, std::string_view name);

}  // namespace sidestep::editor
