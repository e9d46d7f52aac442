#pragma once
// The editor's panels. Each draws into the ImGui window that is open when it is called.
#include "editor_state.h"

namespace sidestep::editor {

void draw_tools(EditorState& e);            // select / add, snap
void draw_aircraft_panel(EditorState& e);   // the list
void draw_inspector(EditorState& e);        // the selected aircraft: properties, live values
float inspector_height();                   // px, the same whatever is selected
void draw_params_panel(EditorState& e);     // model, opinion and simulation parameters
void draw_run_controls(EditorState& e);     // play, pause, step, restart, speed, timeline
void draw_plots(EditorState& e);            // opinion, attention and modes over time
void draw_menu_bar(EditorState& e);         // File, Edit, View
void draw_help(EditorState& e);             // F1: keys and mouse
void draw_dialogs(EditorState& e);          // error, unsaved changes, the file browser
void draw_file_dialog(EditorState& e);      // open, save as, export, screenshot

}  // namespace sidestep::editor
