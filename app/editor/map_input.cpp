#include "map_input.h"

#include <cmath>

#include "editing.h"
#include "imgui.h"

namespace sidestep::editor {

namespace {

constexpr float kGrabPixels = 10.0f;  // px, how close a click must be to a handle

float pixel_distance(ScreenPoint a, ScreenPoint b) { return std::hypot(a.x - b.x, a.y - b.y); }

ScreenPoint mouse(const ImGuiIO& io) { return {io.MousePos.x, io.MousePos.y}; }

}  // namespace

MapHit hit_test(const EditorState& e, ScreenPoint p) {
  MapHit best;
  float best_distance = kGrabPixels;
  const auto& list = e.doc.scenario.aircraft;
  auto consider = [&](int i, DragKind kind, Vec2 w, float bonus) {
    const float d = pixel_distance(to_screen(e.view, w), p) - bonus;
    if (d < best_distance) best_distance = d, best = {i, kind};
  };
  for (std::size_t i = 0; i < list.size(); ++i) {
    const int id = static_cast<int>(i);
    const float bonus = id == e.selected ? 2.0f : 0.0f;  // the selected one wins ties
    consider(id, DragKind::target, list[i].target, bonus);
    consider(id, DragKind::start, list[i].start, bonus);
    const RunHistory& h = e.run.history;
    if (h.aircraft() == list.size() && h.samples() > 0) {
      const std::size_t k = h.live.at(shown_sample(e.run), i);
      consider(id, DragKind::none, {h.live.x[k], h.live.y[k]}, bonus);
    }
  }
  return best;
}

void handle_map_mouse(EditorState& e) {
  const ImGuiIO& io = ImGui::GetIO();
  MapInteraction& m = e.map;
  const ScreenPoint p = mouse(io);

  // A drag in progress owns the mouse until release, wherever the cursor goes.
  if (m.drag != DragKind::none) {
    if (!io.MouseDown[0] && !io.MouseDown[1] && !io.MouseDown[2]) {
      m.drag = DragKind::none;
      return;
    }
    if (m.drag == DragKind::pan) {
      e.view.center[0] -= io.MouseDelta.x / e.view.pixels_per_metre;
      e.view.center[1] += io.MouseDelta.y / e.view.pixels_per_metre;
    } else {
      const Vec2 w = to_world(e.view, p);
      move_point(e, m.drag_aircraft, m.drag,
                 snapped(m, {w[0] + m.grab_offset[0], w[1] + m.grab_offset[1]}));
    }
    return;
  }
  if (io.WantCaptureMouse || !contains(e.view, p)) return;

  if (io.MouseWheel != 0.0f) zoom_at(e.view, p, std::pow(1.15, io.MouseWheel));
  if (ImGui::IsMouseClicked(1) || ImGui::IsMouseClicked(2)) {
    m.drag = DragKind::pan;
    return;
  }
  if (!ImGui::IsMouseClicked(0)) return;

  const Vec2 w = snapped(m, to_world(e.view, p));
  if (m.tool == Tool::add_aircraft) {
    if (!m.pending_start) {
      m.pending_start = w;
      e.status = "now click the target of the new aircraft (Esc cancels)";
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
  if (hit.kind == DragKind::none) return;
  const AircraftDef& a = e.doc.scenario.aircraft[static_cast<std::size_t>(hit.aircraft)];
  const Vec2 handle = hit.kind == DragKind::start ? a.start : a.target;
  const Vec2 under = to_world(e.view, p);
  m.drag = hit.kind;
  m.drag_aircraft = hit.aircraft;
  m.grab_offset = m.snap ? Vec2{0.0, 0.0} : Vec2{handle[0] - under[0], handle[1] - under[1]};
}

}  // namespace sidestep::editor
