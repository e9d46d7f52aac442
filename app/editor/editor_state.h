#pragma once
// Everything the editor knows, in one plain struct passed to every panel (no statics).
#include <cstdint>
#include <optional>
#include <string>

#include "camera.h"
#include "document.h"
#include "live_run.h"
#include "video_export.h"

namespace sidestep::editor {

enum class Tool { select, add_aircraft };

// What a mouse drag on the map is moving.
enum class DragKind { none, start, target, pan };

struct MapInteraction {
  Tool tool = Tool::select;
  std::optional<Vec2> pending_start;  // m, add tool: the start clicked, target next
  DragKind drag = DragKind::none;
  int drag_aircraft = -1;
  Vec2 grab_offset{0.0, 0.0};         // m, handle position minus mouse position
  bool snap = false;
  double grid = 1.0;                  // m, snap spacing
};

// Something that would discard unsaved changes, waiting for the user's answer.
enum class PendingAction { none, new_scenario, open, quit };

struct Dialogs {
  std::string error;            // shown in a modal popup until dismissed
  bool error_opened = false;
  PendingAction pending = PendingAction::none;
  std::string pending_path;     // for PendingAction::open
  bool ask_unsaved = false;     // the "save changes?" prompt
  bool ask_open = false, ask_save_as = false, ask_export = false;
  char path_buffer[1024] = "";
  char export_buffer[1024] = "";
  bool export_compare = true;
};

struct ViewOptions {
  bool show_ghost = true;
  bool show_plots = true;
  bool show_legend = true;
  bool show_trails = true;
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
  int selected = -1;             // aircraft index, -1: none
  std::string status;            // one line under the menu: what just happened
  std::string sidestep_binary;   // build/bin/sidestep, for video export
  bool quit = false;             // leave the main loop now
  std::int64_t frame = 0;
  double frame_ms = 0.0;         // smoothed wall time per frame
};

void set_error(EditorState& e, std::string message);
// After opening a scenario: fit the view; crowds get no ghost run and no trails.
void adapt_to_scenario(EditorState& e);

inline constexpr std::size_t kCrowd = 200;  // aircraft; more: the crowd defaults

}  // namespace sidestep::editor
