#pragma once
// The editor's panels. Each draws into the ImGui window that is open when it is called.
#include "editor_state.h"

namespace sidestep::editor {

void draw_tools(EditorState& e);            // select / add, snap
void draw_aircraft_panel(EditorState& e);   // the list and the selected aircraft
void draw_params_panel(EditorState& e);     // model, opinion and simulation parameters
void draw_run_controls(EditorState& e);     // play, pause, step, restart, speed, timeline
void draw_plots(EditorState& e);            // opinion, attention and modes over time
void draw_menu_bar(EditorState& e);         // File, Edit, View
void draw_dialogs(EditorState& e);          // error, unsaved changes, open, save as, export

}  // namespace sidestep::editor
