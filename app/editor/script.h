#pragma once
// `--script FILE`: timed input events, so that tests drive the editor under Xvfb
// through the same input path as a user. One command per line; `#` starts a comment;
// `frame N` before a command delays it to frame N at the earliest. See docs/editor.md
// for the full list. Points are `world X Y` (m, through the current view), `screen X Y`
// (px), `item NAME` (the centre of a named widget: a label, "File", "File>Save", ...),
// or `aircraft N` (where aircraft N is drawn at the moment shown); a drag's second
// point may also be `by DX DY` (px from the first) or just `X Y` (same kind as the first).
//
//   click POINT [left|right|middle]     double-click POINT      move POINT (hover)
//   drag POINT -> POINT [FRAMES]        press, move over FRAMES frames (10), release
//   wheel POINT AMOUNT                  key [ctrl+][shift+]NAME (a tap: down for one
//                                       frame, as a quick real tap between two frames)
//   type TEXT                           characters typed into the focused field
//   wait N                              wait-for CONDITION [MAX_FRAMES]  (default 600)
//   set SECTION.KEY VALUE   open PATH   save [PATH]   export PATH   screenshot PATH
//   drop PATH...                        files dropped on the window
//   scrub T                             show the recorded moment at T s (as the timeline)
//   note-mark NAME                      remember where a widget is (expect mark-unmoved)
//   expect WHAT ...                     a failed expectation: message on stderr, exit 1
//   quit
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "ui_marks.h"
#include "window.h"

namespace sidestep::editor {

struct EditorState;

enum class Coord { none, world, screen, item, aircraft, by };

struct ScriptPoint {
  Coord coord = Coord::none;
  double x = 0.0, y = 0.0;  // m (world), px (screen, by)
  std::string item;         // Coord::item: the widget's mark name
  int aircraft = -1;        // Coord::aircraft
};

// The mouse as a script holds it during one frame: at from + (to - from) * t.
struct ScriptPointer {
  ScriptPoint from, to;     // from.coord none: stays where it was, buttons up
  double t = 0.0;
  bool down[3] = {false, false, false};
};

// A non-input command, run at the start of its frame.
struct ScriptAction {
  std::string verb;               // set, open, save, screenshot, export, drop, expect, ...
  std::vector<std::string> args;
  std::string where;              // "FILE:LINE", for messages
};

struct ScriptFrame {
  ScriptPointer pointer;
  int key = -1;                   // GLFW key code held down during this frame
  bool ctrl = false, shift = false;
  bool double_click = false;      // this press may complete a double-click, however slow the frames
  float wheel = 0.0f;
  std::string text;               // typed characters
  std::vector<ScriptAction> actions;
};

struct Script {
  std::vector<ScriptFrame> frames;
};

// Returns "" or an error "FILE:LINE: what" (bad scripts are bad input: exit 2).
std::string parse_script(std::string_view text, const std::string& name, Script& out);
std::string load_script(const std::string& path, Script& out);

// Plays a script, one frame per window frame; a wait-for holds it until its condition.
class ScriptRunner {
 public:
  explicit ScriptRunner(const Script* script) : script_(script) {}
  bool active() const { return script_ != nullptr; }
  bool done() const { return !script_ || cursor_ >= script_->frames.size(); }
  // Before ImGui::NewFrame: this frame's mouse, wheel and text replace the real ones;
  // its key goes in as a tap (the window lets it go on the next frame).
  void feed_input(const EditorState& e, WindowInbox& inbox);
  // After the layout: this frame's commands. screenshot: a path to save the window to.
  void run_actions(EditorState& e, std::string& screenshot);
  // At the end of the frame: on to the next one, unless a wait-for holds or the
  // frame's item has not shown up yet (a command waits up to 30 frames for it).
  void end_frame();
  int failures() const { return failures_; }  // expectations that failed

 private:
  bool expect(EditorState& e, const ScriptAction& a);
  bool condition(const EditorState& e, const ScriptAction& a, std::string& seen);
  const Script* script_;
  std::size_t cursor_ = 0;
  bool waiting_ = false;       // a wait-for is not satisfied yet: this frame again
  bool looking_ = false;       // this frame's item is not on screen yet: this frame again
  long long held_frames_ = 0;
  long long item_wait_ = 0;    // frames waited for an item to show up
  std::string missing_item_;   // an item that never showed up: its command's other frames skip it
  float mouse_x_ = -1, mouse_y_ = -1;
  int failures_ = 0;
  std::map<std::string, MarkRect> noted_;  // note-mark
};

}  // namespace sidestep::editor
