#include "map_input.h"

#include <cmath>

#include "editing.h"
#include "imgui.h"

namespace sidestep::editor {

namespace {

constexpr float kGrabPixels = 10.0f;  // px at scale 1, how close a click must be to a handle

float pixel_distance(ScreenPoint a, ScreenPoint b) { return std::hypot(a.x - b.x, a.y - b.y); }

ScreenPoint mouse(const ImGuiIO& io) { return {io.MousePos.x, io.MousePos.y}; }

// Releases a drag: an aircraft in flight is put where it was dropped.
void end_drag(EditorState& e) {
  MapInteraction& m = e.map;
  if (m.drag == DragKind::aircraft) {
    if (m.moved) move_in_flight(e, m.drag_aircraft, m.drag_to);  // a plain click only selects
    if (m.was_playing) set_playing(e.run, true);
  }
  m.drag = DragKind::none;
}

}  // namespace

bool shown_position(const EditorState& e, std::size_t i, Vec2& out) {
  const RunHistory& h = e.run.history;
  if (h.aircraft() != e.doc.scenario.aircraft.size() || h.samples() == 0 || i >= h.aircraft()) return false;
  const std::size_t k = h.live.at(shown_sample(e.run), i);
  out = {h.live.x[k], h.live.y[k]};
  return true;
}

MapHit hit_test(const EditorState& e, ScreenPoint p) {
  MapHit best;
  float best_distance = kGrabPixels * e.ui_scale;
  const auto& list = e.doc.scenario.aircraft;
  auto consider = [&](int i, DragKind kind, Vec2 w, float bonus) {
    const float d = pixel_distance(to_screen(e.view, w), p) - bonus;
    if (d < best_distance) best_distance = d, best = {i, kind};
  };
  // Before the first step the aircraft sit on their starts: the start handle wins.
  const bool flying = shown_sample(e.run) > 0 && e.run.problem.empty();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const int id = static_cast<int>(i);
    const float bonus = id == e.selected ? 2.0f : 0.0f;  // the selected one wins ties
    consider(id, DragKind::target, list[i].target, bonus);
    consider(id, DragKind::start, list[i].start, bonus);
    Vec2 at;
    if (flying && shown_position(e, i, at)) consider(id, DragKind::aircraft, at, bonus + 0.5f);
  }
  return best;
}

void handle_map_mouse(EditorState& e) {
  const ImGuiIO& io = ImGui::GetIO();
  MapInteraction& m = e.map;
  const ScreenPoint p = mouse(io);
  m.cursor.reset();
  if (contains(e.view, p) && (!io.WantCaptureMouse || m.drag != DragKind::none))
    m.cursor = placed(e, to_world(e.view, p));

  // A drag in progress owns the mouse until release, wherever the cursor goes.
  if (m.drag != DragKind::none) {
    if (!io.MouseDown[0] && !io.MouseDown[1] && !io.MouseDown[2]) {
      end_drag(e);
      return;
    }
    if (m.drag == DragKind::pan) {
      e.view.center[0] -= io.MouseDelta.x / e.view.pixels_per_metre;
      e.view.center[1] += io.MouseDelta.y / e.view.pixels_per_metre;
      return;
    }
    m.moved = m.moved || pixel_distance(p, m.press_at) > 3.0f * e.ui_scale;
    const Vec2 w = to_world(e.view, p);
    const Vec2 to = placed(e, {w[0] + m.grab_offset[0], w[1] + m.grab_offset[1]});
    if (m.drag == DragKind::aircraft) m.drag_to = to;
    else move_point(e, m.drag_aircraft, m.drag, to);
    return;
  }
  if (io.WantCaptureMouse || !contains(e.view, p)) return;

  if (io.MouseWheel != 0.0f) zoom_at(e.view, p, std::pow(1.15, io.MouseWheel));
  if (ImGui::IsMouseClicked(1) || ImGui::IsMouseClicked(2)) {
    m.drag = DragKind::pan;
    return;
  }
  if (!ImGui::IsMouseClicked(0)) return;

  const Vec2 w = placed(e, to_world(e.view, p));
  if (m.tool == Tool::add_aircraft) {
    if (!m.pending_start) {
      m.pending_start = w;
      set_status(e, "now click the target of the new aircraft (Esc cancels)");
    } else if (*m.pending_start != w) {
      add_aircraft(e, *m.pending_start, w);  // and stay in the tool to add more
      m.pending_start.reset();
    }
    return;
  }
  const MapHit hit = hit_test(e, p);
  e.selected = hit.aircraft;
  if (hit.aircraft < 0) {
    m.drag = DragKind::pan;  // dragging empty map pans it
    return;
  }
  const AircraftDef& a = e.doc.scenario.aircraft[static_cast<std::size_t>(hit.aircraft)];
  Vec2 handle = hit.kind == DragKind::start ? a.start : a.target;
  if (hit.kind == DragKind::aircraft) {
    shown_position(e, static_cast<std::size_t>(hit.aircraft), handle);
    m.drag_to = handle;
    m.was_playing = e.run.playing;
    e.run.playing = false;  // held while it is dragged
  }
  const Vec2 under = to_world(e.view, p);
  m.drag = hit.kind;
  m.drag_aircraft = hit.aircraft;
  m.press_at = p;
  m.moved = false;
  m.grab_offset = m.snap ? Vec2{0.0, 0.0} : Vec2{handle[0] - under[0], handle[1] - under[1]};
}

}  // namespace sidestep::editor
