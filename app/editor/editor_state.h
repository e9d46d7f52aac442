#pragma once
// Everything the editor knows, in one plain struct passed to every panel (no statics).
#include <cstdint>
#include <optional>
#include <string>

#include "camera.h"
#include "document.h"
#include "file_browser.h"
#include "live_run.h"
#include "recent_files.h"
#include "ui_marks.h"
#include "video_export.h"

namespace sidestep::editor {

enum class Tool { select, add_aircraft };

// What a mouse drag on the map is moving: a start or target handle, the map, or an
// aircraft in flight (a perturbation of the run, see perturbation.h).
enum class DragKind { none, start, target, pan, aircraft };

struct MapInteraction {
  Tool tool = Tool::select;
  std::optional<Vec2> pending_start;  // m, add tool: the start clicked, target next
  DragKind drag = DragKind::none;
  int drag_aircraft = -1;
  Vec2 grab_offset{0.0, 0.0};         // m, handle position minus mouse position
  Vec2 drag_to{0.0, 0.0};             // m, an aircraft in flight: where it would be put
  bool was_playing = false;           // an aircraft drag holds the run; play on after it
  ScreenPoint press_at;               // px, where the drag began
  bool moved = false;                 // the mouse went more than a few pixels from there
  bool snap = false;
  double grid = 1.0;                  // m, snap spacing
  std::optional<Vec2> cursor;         // m, the mouse over the map (rounded as a click would be)
};

// Something that would discard unsaved changes, waiting for the user's answer.
enum class PendingAction { none, new_scenario, open, quit };

struct Dialogs {
  std::string error;            // shown in a modal popup until dismissed
  std::string error_title = "Error";
  bool error_opened = false;
  PendingAction pending = PendingAction::none;
  std::string pending_path;     // for PendingAction::open
  bool ask_unsaved = false;     // the "save changes?" prompt
  FileBrowser browser;          // open, save as, export, screenshot (one at a time)
};

struct ViewOptions {
  bool show_ghost = true;
  bool show_plots = true;
  bool show_legend = true;
  bool show_trails = true;
  bool show_help = false;       // F1
  bool fit_requested = true;
};

struct EditorState {
  Document doc;
  LiveRun run;
  MapView view;
  MapInteraction map;
  Dialogs dialogs;
  ViewOptions options;
  VideoExport video;
  RecentFiles recent;
  UiMarks marks;                 // where named widgets are, for scripts
  float ui_scale = 1.0f;         // HiDPI: sizes in px are multiplied by it
  int selected = -1;             // aircraft index, -1: none
  std::string status;            // one line in the menu bar: what just happened
  std::uint64_t status_generation = ~0ull;  // shown only while doc.generation equals it; ~0: always
  std::string screenshot_request;  // File > Save screenshot: saved after the next frame
  int screenshot_delay = 0;        // frames to wait, so that the dialog is gone from the picture
  bool menu_open = false;        // a menu of the menu bar is open (this frame)
  bool close_menus = false;      // Esc: close the open menu on the next frame
  std::string sidestep_binary;   // build/bin/sidestep, for video export
  bool quit = false;             // leave the main loop now
  std::int64_t frame = 0;
  double frame_ms = 0.0;         // smoothed wall time per frame
};

void set_error(EditorState& e, std::string message, std::string title = "Error");
// A status line; until_edit: only while the document stays as it is ("saved FILE").
void set_status(EditorState& e, std::string text, bool until_edit = false);
std::string shown_status(const EditorState& e);
// After opening a scenario: fit the view; crowds get no ghost run and no trails.
void adapt_to_scenario(EditorState& e);
// A modal dialog holds the keyboard (shortcuts wait).
bool modal_open(const EditorState& e);

inline constexpr std::size_t kCrowd = 200;  // aircraft; more: the crowd defaults

}  // namespace sidestep::editor
