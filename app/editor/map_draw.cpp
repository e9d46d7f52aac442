#include "map_draw.h"

#include <cmath>

#include "imgui.h"
#include "map_input.h"

namespace sidestep::editor {

namespace {

ImVec2 im(ScreenPoint p) { return {p.x, p.y}; }

ImU32 im_colour(render::Rgba c, int alpha = -1) {
  return IM_COL32(c.r, c.g, c.b, alpha < 0 ? c.a : alpha);
}

}  // namespace

render::Camera camera_of(const MapView& v) {
  return {v.center[0], v.center[1], v.pixels_per_metre};
}

namespace {

render::Viewport area_of(const MapView& v) {
  return {static_cast<int>(std::lround(v.area_left)), static_cast<int>(std::lround(v.area_top)),
          static_cast<int>(std::lround(v.area_width)), static_cast<int>(std::lround(v.area_height))};
}

}  // namespace

render::DrawOptions map_draw_options(const EditorState& e) {
  render::DrawOptions o;
  o.header = false;        // the clock is in the run panel
  o.opinion_plot = false;  // the plots panel shows opinions and more
  o.selected = e.selected;
  o.legend = e.options.show_legend;
  o.trails = e.options.show_trails;
  return o;
}

void set_map_area(EditorState& e, const render::FontAtlas& font, float left, float top,
                  float width, float height) {
  MapView& v = e.view;
  v.area_left = left, v.area_top = top, v.area_width = width, v.area_height = height;
  const render::Viewport scene = render::scene_viewport(area_of(v), map_draw_options(e), font);
  v.left = static_cast<float>(scene.x), v.top = static_cast<float>(scene.y);
  v.width = static_cast<float>(scene.width), v.height = static_cast<float>(scene.height);
}

void draw_map(const EditorState& e, render::Renderer& r, int fb_w, int fb_h) {
  r.begin_frame(fb_w, fb_h);
  const RunHistory& h = e.run.history;
  if (h.samples() == 0) return;
  render::FrameInput in;
  in.scenario = &e.run.scenario;
  in.run = &h.live;
  in.time = h.live.time[shown_sample(e.run)];
  in.ghost = e.options.show_ghost && h.ghost.frames() > 0 ? &h.ghost : nullptr;
  in.options = map_draw_options(e);
  r.draw(in, area_of(e.view), camera_of(e.view));
}

void draw_map_overlays(const EditorState& e) {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const MapView& v = e.view;
  dl->PushClipRect({v.area_left, v.area_top},
                   {v.area_left + v.area_width, v.area_top + v.area_height}, false);
  const auto& list = e.doc.scenario.aircraft;
  const ImU32 ink = im_colour(render::palette::ink);

  // The selected aircraft's start and target, bold: they are the drag handles.
  if (e.selected >= 0 && static_cast<std::size_t>(e.selected) < list.size()) {
    const AircraftDef& a = list[static_cast<std::size_t>(e.selected)];
    const ImVec2 s = im(to_screen(v, a.start)), t = im(to_screen(v, a.target));
    dl->AddLine(s, t, IM_COL32(34, 34, 38, 70), 1.0f);
    dl->AddCircle(s, 9.0f, ink, 20, 2.0f);
    dl->AddRect({t.x - 8, t.y - 8}, {t.x + 8, t.y + 8}, ink, 0.0f, 0, 2.0f);
    dl->AddText({t.x + 11, t.y - 7}, ink, (a.name + " target").c_str());
  }
  // Under the mouse: what a click would pick.
  const ImGuiIO& io = ImGui::GetIO();
  const ScreenPoint mouse{io.MousePos.x, io.MousePos.y};
  if (!io.WantCaptureMouse && contains(v, mouse) && e.map.drag == DragKind::none &&
      e.map.tool == Tool::select) {
    const MapHit hit = hit_test(e, mouse);
    if (hit.aircraft >= 0 && hit.kind != DragKind::none) {
      const AircraftDef& a = list[static_cast<std::size_t>(hit.aircraft)];
      const ImVec2 p = im(to_screen(v, hit.kind == DragKind::start ? a.start : a.target));
      dl->AddCircle(p, 12.0f, IM_COL32(31, 119, 180, 200), 24, 2.0f);
    }
  }
  // Adding: the start clicked so far and a rubber band to the cursor; a hint.
  if (e.map.tool == Tool::add_aircraft) {
    const char* hint = e.map.pending_start
                           ? "Adding aircraft: click its target  (Esc: stop adding)"
                           : "Adding aircraft: click its start  (Esc: stop adding)";
    const ImVec2 size = ImGui::CalcTextSize(hint);
    const ImVec2 at(v.left + (v.width - size.x) / 2, v.area_top + 10);
    dl->AddRectFilled({at.x - 8, at.y - 4}, {at.x + size.x + 8, at.y + size.y + 4},
                      IM_COL32(34, 34, 38, 220), 4.0f);
    dl->AddText(at, IM_COL32(255, 255, 255, 255), hint);
  }
  if (e.map.pending_start) {
    const ImVec2 s = im(to_screen(v, *e.map.pending_start));
    dl->AddCircle(s, 7.0f, ink, 20, 2.5f);
    if (contains(v, mouse)) dl->AddLine(s, io.MousePos, IM_COL32(34, 34, 38, 160), 1.5f);
  }
  dl->PopClipRect();
}

}  // namespace sidestep::editor
