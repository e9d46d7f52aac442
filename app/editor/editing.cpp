#include "editing.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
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

// x rounded to a multiple of step, exactly: 1/step is an integer for steps below 1.
double round_to(double x, double step) {
  if (step >= 1.0) return std::round(x / step) * step;
  const double per_metre = std::round(1.0 / step);
  return std::round(x * per_metre) / per_metre;
}

void remember_file(EditorState& e, const std::string& path) {
  if (std::string error = remember(e.recent, path); !error.empty())
    std::fprintf(stderr, "sidestep-editor: recent files not kept: %s\n", error.c_str());
}

}  // namespace

void set_error(EditorState& e, std::string message, std::string title) {
  e.dialogs.error = std::move(message);
  e.dialogs.error_title = std::move(title);
  e.dialogs.error_opened = false;
}

void set_status(EditorState& e, std::string text, bool until_edit) {
  e.status = std::move(text);
  e.status_generation = until_edit ? e.doc.generation : ~0ull;
}

std::string shown_status(const EditorState& e) {
  return e.status_generation == ~0ull || e.status_generation == e.doc.generation ? e.status : "";
}

bool modal_open(const EditorState& e) {
  const Dialogs& d = e.dialogs;
  return !d.error.empty() || d.ask_unsaved || d.browser.purpose != BrowsePurpose::none;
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
  set_status(e, "added " + a.name + " (Esc: stop adding)");
}

void delete_selected(EditorState& e) {
  if (!valid_index(e, e.selected)) return;
  auto& list = e.doc.scenario.aircraft;
  set_status(e, "deleted " + list[static_cast<std::size_t>(e.selected)].name);
  list.erase(list.begin() + e.selected);
  forget_aircraft(e.doc.moves, static_cast<std::size_t>(e.selected));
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
  set_status(e, "duplicated as " + copy.name);
}

void move_point(EditorState& e, int aircraft, DragKind which, Vec2 to) {
  if (!valid_index(e, aircraft)) return;
  AircraftDef& a = e.doc.scenario.aircraft[static_cast<std::size_t>(aircraft)];
  Vec2& p = which == DragKind::start ? a.start : a.target;
  if (p == to) return;
  p = to;
  note_change(e.doc);
}

bool move_in_flight(EditorState& e, int aircraft, Vec2 to) {
  const RunHistory& h = e.run.history;
  if (!valid_index(e, aircraft) || !e.run.problem.empty() || h.step.empty()) return false;
  const std::size_t shown = shown_sample(e.run);
  commit_move(e.doc, {h.step[shown], static_cast<std::size_t>(aircraft), to});
  char text[200];
  std::snprintf(text, sizeof text,
                "moved %s to (%g, %g) m at t = %.2f s: the run goes on from there (Ctrl+Z takes it "
                "back; moves are not saved in the file)",
                e.doc.scenario.aircraft[static_cast<std::size_t>(aircraft)].name.c_str(), to[0], to[1],
                h.live.time[shown]);
  set_status(e, text);
  return true;
}

std::string set_value(EditorState& e, const std::string& key, const std::string& value) {
  // Round trip through the file reader: the value is checked exactly like --set.
  ScenarioLoad load = parse_scenario(to_toml(e.doc.scenario), "set", {key + "=" + value});
  if (!load.ok()) return load.error;
  e.doc.scenario = std::move(load.scenario);
  note_change(e.doc);
  commit_edit(e.doc);
  set_status(e, "set " + key + " = " + value);
  return "";
}

double display_step(double pixels_per_metre) {
  const double pixel = 1.0 / std::max(1e-9, pixels_per_metre);
  double step = std::pow(10.0, std::floor(std::log10(pixel)));
  for (double factor : {1.0, 2.0, 5.0, 10.0})
    if (step * factor >= pixel * (1 - 1e-9)) return step * factor;
  return step * 10.0;
}

Vec2 placed(const EditorState& e, Vec2 p) {
  const MapInteraction& m = e.map;
  const double step = m.snap && m.grid > 0 ? m.grid : display_step(e.view.pixels_per_metre);
  return {round_to(p[0], step), round_to(p[1], step)};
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
      set_status(e, "new scenario: press A (or the Add button) and click a start, then a target");
      break;
    }
    case PendingAction::open:
      if (std::string error = open_file(e.doc, e.dialogs.pending_path); !error.empty()) {
        set_error(e, "Could not open " + e.dialogs.pending_path + ":\n" + error +
                         "\n\nThe current scenario is unchanged.");
      } else {
        e.selected = -1;
        adapt_to_scenario(e);
        remember_file(e, e.doc.path);
        set_status(e, "opened " + e.doc.path, true);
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
    browse_for(e, BrowsePurpose::save_as);
    return;
  }
  if (std::string error = save_file(e.doc, target); !error.empty()) {
    set_error(e, error);
    set_status(e, "not saved: " + target);
    e.dialogs.pending = PendingAction::none;  // a failed save never discards anything
    return;
  }
  remember_file(e, target);
  set_status(e, "saved " + target, true);
}

void open_dropped(EditorState& e, const std::vector<std::string>& paths) {
  for (const std::string& p : paths) {
    if (std::filesystem::path(p).extension() == ".toml") {
      request_open(e, p);
      return;
    }
  }
  if (!paths.empty())
    set_error(e, "Dropped " + paths.front() +
                     ":\nnot a scenario. Drop a .toml file on the window to open it.");
}

void browse_for(EditorState& e, BrowsePurpose p) {
  namespace fs = std::filesystem;
  const std::string& doc = e.doc.path;
  // Scenarios: beside the current file. Videos and pictures: the current directory,
  // never inside the source tree next to the scenario.
  const std::string scenario_folder = doc.empty() ? "" : fs::path(doc).parent_path().string();
  switch (p) {
    case BrowsePurpose::open:
      start_browsing(e.dialogs.browser, p, scenario_folder, "");
      break;
    case BrowsePurpose::save_as:
      start_browsing(e.dialogs.browser, p, scenario_folder, file_name_like(doc, "scenario", ".toml"));
      break;
    case BrowsePurpose::export_video:
      start_browsing(e.dialogs.browser, p, "", file_name_like(doc, "scenario", ".mp4"));
      break;
    case BrowsePurpose::screenshot:
      start_browsing(e.dialogs.browser, p, "", file_name_like(doc, "sidestep", "-screenshot.png"));
      break;
    case BrowsePurpose::none:
      break;
  }
}

void act_on_chosen(EditorState& e, const std::string& path) {
  FileBrowser& b = e.dialogs.browser;
  const BrowsePurpose p = b.purpose;
  b.purpose = BrowsePurpose::none;
  switch (p) {
    case BrowsePurpose::open:
      request_open(e, path);
      break;
    case BrowsePurpose::save_as:
      save(e, path);
      if (!is_dirty(e.doc) && e.dialogs.pending != PendingAction::none) perform_pending(e);
      break;
    case BrowsePurpose::export_video:
      if (std::string error = start_video_export(e.video, e.sidestep_binary, e.doc.scenario, path,
                                                 {b.compare, b.width, b.height});
          !error.empty())
        set_error(e, error);
      else
        set_status(e, "exporting " + path);
      break;
    case BrowsePurpose::screenshot:
      e.screenshot_request = path;
      e.screenshot_delay = 1;  // the next frame, without this dialog
      break;
    case BrowsePurpose::none:
      break;
  }
}

}  // namespace sidestep::editor
