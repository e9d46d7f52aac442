// Playing a `--script` (script.h): its input replaces the real mouse and keyboard, its
// commands act on the editor, and its expectations check what the editor shows.
#include "script.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <type_traits>
#include <variant>

#define GLFW_INCLUDE_NONE  // only the modifier bits
#include <GLFW/glfw3.h>

#include "core/param_table.h"
#include "editing.h"
#include "imgui.h"
#include "live_values.h"
#include "map_input.h"

namespace sidestep::editor {

namespace {

constexpr long long kDefaultWait = 600;  // frames a wait-for waits at most
constexpr long long kItemWait = 30;      // frames a command waits for its item to show up

std::string joined(const std::vector<std::string>& words, std::size_t from = 0) {
  std::string out;
  for (std::size_t k = from; k < words.size(); ++k) out += (out.empty() ? "" : " ") + words[k];
  return out;
}

// A point on screen now; false (and why) when it is not there.
bool resolve(const ScriptPoint& p, const EditorState& e, float& x, float& y, std::string& why) {
  switch (p.coord) {
    case Coord::world: {
      const ScreenPoint s = to_screen(e.view, {p.x, p.y});
      x = s.x, y = s.y;
      return true;
    }
    case Coord::screen:
      x = static_cast<float>(p.x), y = static_cast<float>(p.y);
      return true;
    case Coord::item:
      if (const auto at = find_mark(e.marks, p.item)) {
        x = at->x, y = at->y;
        return true;
      }
      why = "no item '" + p.item + "' on screen";
      return false;
    case Coord::aircraft: {
      Vec2 w;
      if (!shown_position(e, static_cast<std::size_t>(p.aircraft), w)) {
        why = "no aircraft " + std::to_string(p.aircraft) + " drawn";
        return false;
      }
      const ScreenPoint s = to_screen(e.view, w);
      x = s.x, y = s.y;
      return true;
    }
    case Coord::by:
    case Coord::none:
      break;
  }
  why = "no point";
  return false;
}

// The number a key names in s, spelled as --set spells it ("opinion.damping",
// "sim.dt", "aircraft.1.start_x"); nothing for other keys or an absent value.
std::optional<double> scenario_value(const Scenario& s, const std::string& key) {
  const auto path = find_param(key);
  if (!path) return std::nullopt;
  const bool of_aircraft = path->param->section == Section::aircraft;
  if (of_aircraft && (!path->aircraft || *path->aircraft >= s.aircraft.size())) return std::nullopt;
  return std::visit(
      [&](const auto& field) -> std::optional<double> {
        using Field = std::remove_cvref_t<decltype(field)>;
        if constexpr (std::is_same_v<Field, const double*> || std::is_same_v<Field, const unsigned long long*>)
          return static_cast<double>(*field);
        else if constexpr (std::is_same_v<Field, const std::optional<double>*>)
          return *field;
        else if constexpr (std::is_same_v<Field, const Vec2*>)
          return path->component < 0 ? std::nullopt
                                     : std::optional<double>((*field)[static_cast<std::size_t>(path->component)]);
        else
          return std::nullopt;
      },
      path->param->const_field(s, path->aircraft.value_or(0)));
}

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

double arg_number(const ScriptAction& a, std::size_t i) {
  return i < a.args.size() ? std::strtod(a.args[i].c_str(), nullptr) : 0.0;
}

// An index argument; anything but a whole number from 0 is "none" (SIZE_MAX).
std::size_t arg_index(const ScriptAction& a, std::size_t i) {
  const double v = arg_number(a, i);
  return v >= 0 && v < 1e9 && v == std::floor(v) ? static_cast<std::size_t>(v) : SIZE_MAX;
}

const char* dialog_name(const EditorState& e) {
  if (!e.dialogs.error.empty()) return "message";
  if (e.dialogs.ask_unsaved) return "unsaved";
  switch (e.dialogs.browser.purpose) {
    case BrowsePurpose::open: return "open";
    case BrowsePurpose::save_as: return "save-as";
    case BrowsePurpose::export_video: return "export";
    case BrowsePurpose::screenshot: return "screenshot";
    case BrowsePurpose::none: break;
  }
  return "none";
}

}  // namespace

void ScriptRunner::feed_input(const EditorState& e, WindowInbox& inbox) {
  static const ScriptFrame kIdle{};
  const ScriptFrame& f = done() || waiting_ ? kIdle : script_->frames[cursor_];
  looking_ = false;
  ImGuiIO& io = ImGui::GetIO();
  const ScriptPointer& p = f.pointer;
  bool down[3] = {p.down[0], p.down[1], p.down[2]};
  if (p.from.coord != Coord::none) {
    std::string why;
    float ax = 0, ay = 0, bx = 0, by = 0;
    bool ok = resolve(p.from, e, ax, ay, why);
    bx = ax, by = ay;
    if (ok && p.to.coord == Coord::by) bx = ax + static_cast<float>(p.to.x), by = ay + static_cast<float>(p.to.y);
    else if (ok && p.to.coord != Coord::none) ok = resolve(p.to, e, bx, by, why);
    const bool item = p.from.coord == Coord::item || p.to.coord == Coord::item;
    const std::string& name = p.from.coord == Coord::item ? p.from.item : p.to.item;
    if (!ok && item && name == missing_item_) {  // the rest of a command whose item never came
      down[0] = down[1] = down[2] = false;
    } else if (!ok && item && ++item_wait_ <= kItemWait) {  // e.g. a menu item, shown a frame later
      looking_ = true;
      down[0] = down[1] = down[2] = false;
    } else if (ok) {
      missing_item_.clear();
      item_wait_ = 0;
      const float t = static_cast<float>(p.t);
      // Whole pixels, as a real pointer gives (ImGui floors the position).
      mouse_x_ = std::round(ax + (bx - ax) * t), mouse_y_ = std::round(ay + (by - ay) * t);
    } else {
      std::fprintf(stderr, "script frame %zu: %s\n", cursor_, why.c_str());
      ++failures_;
      item_wait_ = 0;
      if (item) missing_item_ = name;
      down[0] = down[1] = down[2] = false;
    }
  }
  io.MousePos = ImVec2(mouse_x_, mouse_y_);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = down[b];
  // However slow the frames (a loaded machine), a scripted double-click is one.
  if (f.double_click) io.MouseDoubleClickTime = 1e6f;
  io.MouseWheel += f.wheel;
  if (!f.text.empty()) io.AddInputCharactersUTF8(f.text.c_str());
  if (f.key >= 0) inbox.taps.push_back({f.key, (f.ctrl ? GLFW_MOD_CONTROL : 0) | (f.shift ? GLFW_MOD_SHIFT : 0)});
}

void ScriptRunner::run_actions(EditorState& e, std::string& screenshot) {
  if (done() || looking_) return;
  waiting_ = false;
  for (const ScriptAction& a : script_->frames[cursor_].actions) {
    const std::string arg = joined(a.args);
    if (a.verb == "set") {
      if (std::string error = set_value(e, a.args[0], joined(a.args, 1)); !error.empty()) set_error(e, error);
    } else if (a.verb == "open") {
      e.dialogs.pending = PendingAction::open;  // scripts never wait for the prompt
      e.dialogs.pending_path = arg;
      perform_pending(e);
    } else if (a.verb == "drop") {
      open_dropped(e, a.args);  // as a user's drop: asks about unsaved changes
    } else if (a.verb == "save") {
      save(e, arg);
    } else if (a.verb == "screenshot") {
      screenshot = arg;
    } else if (a.verb == "export") {
      if (std::string error = start_video_export(e.video, e.sidestep_binary, e.doc.scenario, arg, VideoSettings{});
          !error.empty())
        set_error(e, error);
    } else if (a.verb == "scrub") {
      const RunHistory& h = e.run.history;
      if (h.samples()) scrub_to(e.run, h.live.frame_at(std::strtod(a.args[0].c_str(), nullptr)));
    } else if (a.verb == "quit") {
      e.quit = true;
    } else if (a.verb == "note-mark") {
      const auto it = e.marks.shown.find(mark_name(arg));
      if (it != e.marks.shown.end()) {
        noted_[mark_name(arg)] = it->second;
        item_wait_ = 0;
      } else if (++item_wait_ <= kItemWait) {
        looking_ = true;  // not drawn yet (the first frame): this frame again
        return;
      } else {
        std::fprintf(stderr, "%s: note-mark: no item '%s' on screen\n", a.where.c_str(), arg.c_str());
        ++failures_;
        item_wait_ = 0;
      }
    } else if (a.verb == "wait-for") {
      std::string seen;
      const bool with_argument = a.args[0] == "time" || a.args[0] == "progress" || a.args[0] == "file";
      const std::size_t max_at = with_argument ? 2 : 1;
      const long long max = a.args.size() > max_at ? std::atoll(a.args[max_at].c_str()) : kDefaultWait;
      if (condition(e, a, seen)) {
        held_frames_ = 0;
      } else if (++held_frames_ > max) {
        std::fprintf(stderr, "%s: wait-for %s: not after %lld frames (%s)\n", a.where.c_str(), arg.c_str(),
                     max, seen.c_str());
        ++failures_;
        held_frames_ = 0;
      } else {
        waiting_ = true;
      }
    } else if (a.verb == "expect") {
      if (!expect(e, a)) ++failures_;
    }
  }
}

void ScriptRunner::end_frame() {
  if (!done() && !waiting_ && !looking_) ++cursor_;
}

// The conditions that wait-for waits for (and expect checks).
bool ScriptRunner::condition(const EditorState& e, const ScriptAction& a, std::string& seen) {
  const std::string& what = a.args[0];
  char text[160];
  std::snprintf(text, sizeof text, "t = %.3f s of %.3f s recorded, %s, %s", shown_time(e.run), recorded_time(e.run),
                e.run.playing ? "playing" : "paused", finished(e.run) ? "finished" : "not finished");
  seen = text;
  if (what == "finished") return finished(e.run) && e.run.problem.empty();
  if (what == "arrived") return e.run.problem.empty() && all_arrived(e.run.state);
  if (what == "playing") return e.run.playing;
  if (what == "paused") return !e.run.playing;
  if (what == "time") return shown_time(e.run) >= arg_number(a, 1);
  if (what == "exporting") return e.video.running;
  if (what == "progress") {
    seen = "frame " + std::to_string(e.video.frames_done.load());
    return e.video.running && e.video.frames_done >= static_cast<long>(arg_number(a, 1));
  }
  if (what == "export-done") {
    seen = e.video.running ? "still exporting" : "not exporting";
    return !e.video.running;
  }
  if (what == "file") {
    seen = "no such file";
    std::error_code ec;
    return a.args.size() > 1 && std::filesystem::exists(a.args[1], ec);
  }
  seen = "unknown condition '" + what + "'";
  return false;
}

bool ScriptRunner::expect(EditorState& e, const ScriptAction& a) {
  const std::string& what = a.args[0];
  const std::string rest = joined(a.args, 1);
  bool ok = false;
  std::string seen;
  const Scenario& s = e.doc.scenario;
  if (what == "error") {
    ok = !e.dialogs.error.empty() && e.dialogs.error.find(rest) != std::string::npos;
    seen = e.dialogs.error.empty() ? "no message shown" : "message: " + e.dialogs.error;
  } else if (what == "no-error") {
    ok = e.dialogs.error.empty();
    seen = "message: " + e.dialogs.error;
  } else if (what == "title") {
    ok = e.dialogs.error_title == rest && !e.dialogs.error.empty();
    seen = "title " + e.dialogs.error_title;
  } else if (what == "aircraft") {
    ok = std::to_string(s.aircraft.size()) == rest;
    seen = std::to_string(s.aircraft.size()) + " aircraft";
  } else if (what == "prompt" || what == "no-prompt") {
    ok = e.dialogs.ask_unsaved == (what == "prompt");
    seen = e.dialogs.ask_unsaved ? "the unsaved-changes prompt" : "no unsaved-changes prompt";
  } else if (what == "dirty" || what == "clean") {
    ok = is_dirty(e.doc) == (what == "dirty");
    seen = is_dirty(e.doc) ? "unsaved changes" : "no unsaved changes";
  } else if (what == "status") {
    const std::string status = shown_status(e);
    ok = status.find(rest) != std::string::npos && (!rest.empty() || status.empty());
    seen = "status '" + status + "'";
  } else if (what == "no-status") {
    ok = shown_status(e).empty();
    seen = "status '" + shown_status(e) + "'";
  } else if (what == "menu" || what == "no-menu") {
    ok = e.menu_open == (what == "menu");
    seen = e.menu_open ? "a menu open" : "no menu open";
  } else if (what == "help" || what == "no-help") {
    ok = e.options.show_help == (what == "help");
    seen = e.options.show_help ? "the help shown" : "no help";
  } else if (what == "dialog") {
    ok = rest == dialog_name(e);
    seen = std::string("dialog ") + dialog_name(e);
  } else if (what == "field") {
    ok = e.dialogs.browser.name == rest;
    seen = "field '" + e.dialogs.browser.name + "'";
  } else if (what == "folder") {
    ok = e.dialogs.browser.folder == rest;
    seen = "folder '" + e.dialogs.browser.folder + "'";
  } else if (what == "path") {
    ok = ends_with(e.doc.path, rest);
    seen = "path '" + e.doc.path + "'";
  } else if (what == "recent") {
    for (const std::string& p : e.recent.paths) ok = ok || ends_with(p, rest);
    seen = std::to_string(e.recent.paths.size()) + " recent files";
  } else if (what == "can-run") {
    ok = e.run.problem.empty();
    seen = "cannot run: " + e.run.problem;
  } else if (what == "time" || what == "recorded") {
    const double t = what == "time" ? shown_time(e.run) : recorded_time(e.run);
    ok = t >= arg_number(a, 1) && t <= arg_number(a, 2);
    seen = what + " " + std::to_string(t) + " s";
  } else if (what == "moves") {
    ok = std::to_string(e.doc.moves.size()) == rest;
    seen = std::to_string(e.doc.moves.size()) + " moves";
  } else if (what == "position") {
    Vec2 p{0, 0};
    const bool drawn = shown_position(e, arg_index(a, 1), p);
    ok = drawn && std::hypot(p[0] - arg_number(a, 2), p[1] - arg_number(a, 3)) <= arg_number(a, 4);
    seen = "at (" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ")";
  } else if (what == "start") {
    const std::size_t i = arg_index(a, 1);
    ok = i < s.aircraft.size() && s.aircraft[i].start == Vec2{arg_number(a, 2), arg_number(a, 3)};
    char text[96];
    if (i < s.aircraft.size()) std::snprintf(text, sizeof text, "start [%.17g, %.17g]", s.aircraft[i].start[0], s.aircraft[i].start[1]);
    seen = i < s.aircraft.size() ? text : "no such aircraft";
  } else if (what == "value") {
    const auto v = a.args.size() > 1 ? scenario_value(s, a.args[1]) : std::nullopt;
    ok = v && *v >= arg_number(a, 2) && *v <= arg_number(a, 3);
    char text[32];
    if (v) std::snprintf(text, sizeof text, "%.17g", *v);
    seen = v ? a.args[1] + " = " + text : "no number of this scenario has that key";
  } else if (what == "selected") {
    ok = rest == (e.selected < 0 ? "none" : std::to_string(e.selected));
    seen = "selected " + std::to_string(e.selected);
  } else if (what == "mark-unmoved") {
    const auto now = e.marks.shown.find(mark_name(rest));
    const auto then = noted_.find(mark_name(rest));
    ok = now != e.marks.shown.end() && then != noted_.end() && now->second.x0 == then->second.x0 &&
         now->second.y0 == then->second.y0;
    seen = now == e.marks.shown.end() ? "not on screen" : "at y " + std::to_string(now->second.y0) +
               (then == noted_.end() ? " (never noted)" : ", noted at y " + std::to_string(then->second.y0));
  } else if (what == "live") {  // live N FIELD VALUE [TOL]: what the inspector reads
    const LiveValues v = live_values(e.run, arg_index(a, 1));
    const std::string field = a.args.size() > 2 ? a.args[2] : "";
    if (field == "mode") {
      ok = v.valid && a.args.size() > 3 && a.args[3] == mode_name(v.mode);
      seen = std::string("mode ") + mode_name(v.mode);
    } else {
      const double value = field == "opinion" ? v.opinion : field == "attention" ? v.attention
                           : field == "heading" ? v.heading : field == "safe" ? v.safe
                           : field == "x" ? v.position[0] : field == "y" ? v.position[1]
                           : field == "nearest" ? v.nearest : field == "distance" ? v.nearest_distance : NAN;
      ok = v.valid && std::abs(value - arg_number(a, 3)) <= arg_number(a, 4);
      seen = field + " " + std::to_string(value);
    }
  } else if (what == "cursor") {
    const auto& c = e.map.cursor;
    ok = c && (*c)[0] == arg_number(a, 1) && (*c)[1] == arg_number(a, 2);
    seen = c ? "cursor " + std::to_string((*c)[0]) + ", " + std::to_string((*c)[1]) : "no cursor on the map";
  } else if (what == "no-cursor") {
    ok = !e.map.cursor;
    seen = "cursor shown";
  } else if (what == "move") {  // move K N X Y [TOL]: the K-th move puts aircraft N at (X, Y)
    const std::size_t k = arg_index(a, 1);
    ok = k < e.doc.moves.size() && e.doc.moves[k].aircraft == arg_index(a, 2) &&
         std::abs(e.doc.moves[k].position[0] - arg_number(a, 3)) <= arg_number(a, 5) &&
         std::abs(e.doc.moves[k].position[1] - arg_number(a, 4)) <= arg_number(a, 5);
    seen = std::to_string(e.doc.moves.size()) + " moves";
    if (k < e.doc.moves.size())
      seen += ", this one: aircraft " + std::to_string(e.doc.moves[k].aircraft) + " to (" +
              std::to_string(e.doc.moves[k].position[0]) + ", " + std::to_string(e.doc.moves[k].position[1]) + ")";
  } else if (what == "moved-at") {  // moved-at K: the history shows the K-th move at its step
    const std::size_t k = arg_index(a, 1);
    const RunHistory& h = e.run.history;
    if (k < e.doc.moves.size()) {
      const Perturbation& m = e.doc.moves[k];
      const auto at = std::lower_bound(h.step.begin(), h.step.end(), m.step);
      if (at != h.step.end() && *at == m.step && m.aircraft < h.live.aircraft) {
        const std::size_t i = h.live.at(static_cast<std::size_t>(at - h.step.begin()), m.aircraft);
        ok = std::abs(h.live.x[i] - m.position[0]) < 1e-4 && std::abs(h.live.y[i] - m.position[1]) < 1e-4;
        seen = "recorded at (" + std::to_string(h.live.x[i]) + ", " + std::to_string(h.live.y[i]) + ")";
      } else {
        seen = "the step is not in the history";
      }
    } else {
      seen = "no such move";
    }
  } else if (what == "scale") {
    ok = std::abs(e.ui_scale - arg_number(a, 1)) < 1e-3;
    seen = "scale " + std::to_string(e.ui_scale);
  } else {
    ok = condition(e, a, seen);  // finished, playing, paused, exporting, file PATH ...
  }
  if (!ok) std::fprintf(stderr, "%s: expect %s failed (%s)\n", a.where.c_str(), joined(a.args).c_str(), seen.c_str());
  return ok;
}

}  // namespace sidestep::editor
