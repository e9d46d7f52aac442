#pragma once
// `--script FILE`: timed input events, so that tests can edit a scenario under Xvfb
// through the same input path as a user. One command per line; `#` starts a comment;
// `frame N` before a command delays it to frame N at the earliest. See docs/editor.md.
//
//   click world X Y [right]        press and release at a map point (m) or a
//   click screen X Y [right]       window pixel (px)
//   drag world X Y -> X2 Y2 [N]    press, move over N frames (10), release
//   wheel world X Y AMOUNT         mouse wheel (zoom) at a point
//   key [ctrl+][shift+]NAME        a key press: a-z, 0-9, f1, space, enter, escape,
//                                  delete, backspace, period, tab
//   wait N                         N frames with no input
//   set SECTION.KEY VALUE          change a scenario value (as `sidestep run --set`)
//   open PATH | save [PATH]        file actions (save without PATH: the current file)
//   screenshot PATH                save the window as PNG after this frame
//   export PATH                    export to video (as File > Export, with --compare);
//                                  the editor waits for it before it exits
//   expect error TEXT | no-error | aircraft N | dirty | clean | prompt (unsaved changes)
//                                  a failed expectation: message on stderr, exit 1
//   quit                           leave at once (no prompt)
#include <string>
#include <string_view>
#include <vector>

namespace sidestep::editor {

enum class Coord { none, world, screen };

// The mouse as a script holds it during one frame.
struct ScriptPointer {
  Coord coord = Coord::none;  // none: stays where it was, buttons up
  double x = 0.0, y = 0.0;    // m (world) or px (screen)
  bool down[3] = {false, false, false};
};

// A non-input command, run at the start of its frame.
struct ScriptAction {
  std::string verb;               // set, open, save, screenshot, export, expect, quit
  std::vector<std::string> args;
  std::string where;              // "FILE:LINE", for messages
};

struct ScriptFrame {
  ScriptPointer pointer;
  int key = -1;                   // GLFW key code held down during this frame
  bool ctrl = false, shift = false;
  float wheel = 0.0f;
  std::vector<ScriptAction> actions;
};

struct Script {
  std::vector<ScriptFrame> frames;  // frame k of the script is the window's frame k
};

// Returns "" or an error "FILE:LINE: what" (bad scripts are bad input: exit 2).
std::string parse_script(std::string_view text, const std::string& name, Script& out);
std::string load_script(const std::string& path, Script& out);

}  // namespace sidestep::editor
