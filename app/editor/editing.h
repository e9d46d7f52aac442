#pragma once
// Edits of the scenario that the map, the panels, the shortcuts and scripts share.
// Each changes e.doc.scenario and notes the change (one undo step per gesture).
#include <string>
#include <vector>

#include "editor_state.h"

namespace sidestep::editor {

void add_aircraft(EditorState& e, Vec2 start, Vec2 target);
void delete_selected(EditorState& e);
void duplicate_selected(EditorState& e);
void move_point(EditorState& e, int aircraft, DragKind which, Vec2 to);
// Puts an aircraft somewhere at the moment shown: a move the run continues from (one
// undo step; the file is unchanged). Returns false when there is no run to move in.
bool move_in_flight(EditorState& e, int aircraft, Vec2 to);
// "SECTION.KEY VALUE" as in `sidestep run --set`; returns an error message or "".
std::string set_value(EditorState& e, const std::string& key, const std::string& value);

// Where a click at world point p puts a point: on the grid when snapping, else rounded
// to the finest of 1, 2, 5 x 10^k m that is at least one pixel (-11.9832 -> -12.0 at
// 22 px/m), so that what is saved reads as what was meant.
Vec2 placed(const EditorState& e, Vec2 p);
double display_step(double pixels_per_metre);  // m, that rounding step
// Keep the selection valid after the aircraft list changed (undo, open, delete).
void clamp_selection(EditorState& e);
// Close the open edit once no mouse button and no widget holds it (end of a gesture).
void commit_when_idle(EditorState& e, bool mouse_down, bool widget_active);

// File actions that may discard unsaved changes: they ask first.
void request_new(EditorState& e);
void request_open(EditorState& e, const std::string& path);
void request_quit(EditorState& e);
void perform_pending(EditorState& e);
// Save to path ("" = the document's own path, or ask for one).
void save(EditorState& e, const std::string& path);
// Files dropped on the window: the first scenario (.toml) is opened (asking first if
// there are unsaved changes); anything else is refused with a message.
void open_dropped(EditorState& e, const std::vector<std::string>& paths);
// The browser, opened for a purpose, in the folder and with the name that fit it.
void browse_for(EditorState& e, BrowsePurpose p);
// The browser's choice: open, save as, export or screenshot to path.
void act_on_chosen(EditorState& e, const std::string& path);

}  // namespace sidestep::editor
