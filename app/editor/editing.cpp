#include "editing.h"

#include <cmath>
#include <set>

#include "core/scenario_io.h"

namespace sidestep::editor {

namespace {

std::string unique_name(const Scenario& s) {
  std::set<std::string> used;
  for (const AircraftDef& a : s.aircraft) used.insert(a.name);
  for (std::size_t k = s.aircraft.size() + 1;; ++k) {
    std::string name = "A";
    name += std::to_string(k);  // (not "A" + ...: GCC 12 warns falsely)
    if (!used.count(name)) return name;
  }
}

bool valid_index(const EditorState& e, int i) {
  return i >= 0 && static_cast<std::size_t>(i) < e.doc.scenario.aircraft.size();
}

}  // namespace

void set_error(EditorState& e, std::string message) {
  e.dialogs.error = std::move(message);
  e.dialogs.error_opened = false;
}

void adapt_to_scenario(EditorState& e) {
  const bool crowd = e.doc.scenario.aircraft.size() > kCrowd;
  e.options.fit_requested = true;
  e.options.show_ghost = !crowd;
  e.options.show_trails = !crowd;
  if (e.run.ghost_on != !crowd) {
    e.run.ghost_on = !crowd;
    restart(e.run);  // the history must hold the ghost from t = 0, or not at all
  }
}

void add_aircraft(EditorState& e, Vec2 start, Vec2 target) {
  AircraftDef a;
  a.name = unique_name(e.doc.scenario);
  a.start = start;
  a.target = target;
  e.doc.scenario.aircraft.push_back(a);
  e.selected = static_cast<int>(e.doc.scenario.aircraft.size()) - 1;
  note_change(e.doc);
  commit_edit(e.doc);
  e.status = "added " + a.name + " (Esc: stop adding)";
}

void delete_selected(EditorState& e) {
  if (!valid_index(e, e.selected)) return;
  auto& list = e.doc.scenario.aircraft;
  e.status = "deleted " + list[static_cast<std::size_t>(e.selected)].name;
  list.erase(list.begin() + e.selected);
  e.selected = -1;
  note_change(e.doc);
  commit_edit(e.doc);
}

void duplicate_selected(EditorState& e) {
  if (!valid_index(e, e.selected)) return;
  AircraftDef copy = e.doc.scenario.aircraft[static_cast<std::size_t>(e.selected)];
  // Shift the copy sideways by two radii so that the two do not start in conflict.
  const double dx = copy.target[0] - copy.start[0], dy = copy.target[1] - copy.start[1];
  const double len = std::hypot(dx, dy), shift = 2.0 * e.doc.scenario.model.radius;
  const double nx = len > 0 ? -dy / len : 0.0, ny = len > 0 ? dx / len : 1.0;
  for (Vec2* p : {&copy.start, &copy.target}) (*p)[0] += nx * shift, (*p)[1] += ny * shift;
  copy.name = unique_name(e.doc.scenario);
  e.doc.scenario.aircraft.push_back(copy);
  e.selected = static_cast<int>(e.doc.scenario.aircraft.size()) - 1;
  note_change(e.doc);
  commit_edit(e.doc);
  e.status = "duplicated as " + copy.name;
}

void move_point(EditorState& e, int aircraft, DragKind which, Vec2 to) {
  if (!valid_index(e, aircraft)) return;
  AircraftDef& a = e.doc.scenario.aircraft[static_cast<std::size_t>(aircraft)];
  Vec2& p = which == DragKind::start ? a.start : a.target;
  if (p == to) return;
  p = to;
  note_change(e.doc);
}

std::string set_value(EditorState& e, const std::string& key, const std::string& value) {
  // Round trip through the file reader: the value is checked exactly like --set.
  ScenarioLoad load = parse_scenario(to_toml(e.doc.scenario), "set", {key + "=" + value});
  if (!load.ok()) return load.error;
  e.doc.scenario = std::move(load.scenario);
  note_change(e.doc);
  commit_edit(e.doc);
  e.status = "set " + key + " = " + value;
  return "";
}

Vec2 snapped(const MapInteraction& m, Vec2 p) {
  if (!m.snap || m.grid <= 0) return p;
  return {std::round(p[0] / m.grid) * m.grid, std::round(p[1] / m.grid) * m.grid};
}

void clamp_selection(EditorState& e) {
  if (!valid_index(e, e.selected)) e.selected = -1;
}

void commit_when_idle(EditorState& e, bool mouse_down, bool widget_active) {
  if (e.doc.edit_open && !mouse_down && !widget_active) commit_edit(e.doc);
}

void request_new(EditorState& e) {
  e.dialogs.pending = PendingAction::new_scenario;
  if (is_dirty(e.doc)) e.dialogs.ask_unsaved = true;
  else perform_pending(e);
}

void request_open(EditorState& e, const std::string& path) {
  e.dialogs.pending = PendingAction::open;
  e.dialogs.pending_path = path;
  if (is_dirty(e.doc)) e.dialogs.ask_unsaved = true;
  else perform_pending(e);
}

void request_quit(EditorState& e) {
  e.dialogs.pending = PendingAction::quit;
  if (is_dirty(e.doc)) e.dialogs.ask_unsaved = true;
  else perform_pending(e);
}

void perform_pending(EditorState& e) {
  const PendingAction action = e.dialogs.pending;
  e.dialogs.pending = PendingAction::none;
  e.dialogs.ask_unsaved = false;
  switch (action) {
    case PendingAction::none:
      break;
    case PendingAction::new_scenario: {
      Scenario s = default_scenario();
      s.name = "new scenario";
      const std::uint64_t generation = e.doc.generation + 1;
      e.doc = new_document(std::move(s), "");
      e.doc.generation = generation;
      e.selected = -1;
      adapt_to_scenario(e);
      e.status = "new scenario: press A (or the Add button) and click a start, then a target";
      break;
    }
    case PendingAction::open:
      if (std::string error = open_file(e.doc, e.dialogs.pending_path); !error.empty()) {
        set_error(e, "Could not open " + e.dialogs.pending_path + ":\n" + error +
                         "\n\nThe current scenario is unchanged.");
      } else {
        e.selected = -1;
        adapt_to_scenario(e);
        e.status = "opened " + e.doc.path;
      }
      break;
    case PendingAction::quit:
      e.quit = true;
      break;
  }
}

void save(EditorState& e, const std::string& path) {
  const std::string target = path.empty() ? e.doc.path : path;
  if (target.empty()) {
    e.dialogs.ask_save_as = true;
    return;
  }
  if (std::string error = save_file(e.doc, target); !error.empty()) {
    set_error(e, error);
    e.dialogs.pending = PendingAction::none;  // a failed save never discards anything
    return;
  }
  e.status = "saved " + target;
}

}  // namespace sidestep::editor
