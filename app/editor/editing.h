#pragma once
// Edits of the scenario that the map, the panels, the shortcuts and scripts share.
// Each changes e.doc.scenario and notes the change (one undo step per gesture).
#include <string>

#include "editor_state.h"

namespace sidestep::editor {

void add_aircraft(EditorState& e, Vec2 start, Vec2 target);
void delete_selected(EditorState& e);
void duplicate_selected(EditorState& e);
void move_point(EditorState& e, int aircraft, DragKind which, Vec2 to);
// "SECTION.KEY VALUE" as in `sidestep run --set`; returns an error message or "".
std::string set_value(EditorState& e, const std::string& key, const std::string& value);

Vec2 snapped(const MapInteraction& m, Vec2 p);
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

}  // namespace sidestep::editor
