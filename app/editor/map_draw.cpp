#include "map_draw.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "editing.h"
#include "imgui.h"
#include "map_input.h"

namespace sidestep::editor {

namespace {

ImVec2 im(ScreenPoint p) { return {p.x, p.y}; }

ImU32 im_colour(render::Rgba c, int alpha = -1) {
  return IM_COL32(c.r, c.g, c.b, alpha < 0 ? c.a : alpha);
}

// The renderer draws in its own pixels, ui_scale window pixels each (HiDPI: its text
// and markers grow like the panels').
render::Viewport area_of(const MapView& v, float ui_scale) {
  return {static_cast<int>(std::lround(v.area_left / ui_scale)), static_cast<int>(std::lround(v.area_top / ui_scale)),
          static_cast<int>(std::lround(v.area_width / ui_scale)),
          static_cast<int>(std::lround(v.area_height / ui_scale))};
}

}  // namespace

render::Camera camera_of(const MapView& v, float ui_scale) {
  return {v.center[0], v.center[1], v.pixels_per_metre / ui_scale};
}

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
  const float s = e.ui_scale;
  const render::Viewport scene = render::scene_viewport(area_of(v, s), map_draw_options(e), font);
  v.left = static_cast<float>(scene.x) * s, v.top = static_cast<float>(scene.y) * s;
  v.width = static_cast<float>(scene.width) * s, v.height = static_cast<float>(scene.height) * s;
}

void draw_map(const EditorState& e, render::Renderer& r, int fb_w, int fb_h, float framebuffer_scale) {
  const float ratio = e.ui_scale * framebuffer_scale;  // framebuffer pixels per drawing pixel
  r.begin_frame(static_cast<int>(std::lround(fb_w / ratio)), static_cast<int>(std::lround(fb_h / ratio)), ratio);
  const RunHistory& h = e.run.history;
  if (h.samples() == 0) return;
  render::FrameInput in;
  in.scenario = &e.run.scenario;
  in.run = &h.live;
  in.time = h.live.time[shown_sample(e.run)];
  in.ghost = e.options.show_ghost && h.ghost.frames() > 0 ? &h.ghost : nullptr;
  in.options = map_draw_options(e);
  r.draw(in, area_of(e.view, e.ui_scale), camera_of(e.view, e.ui_scale));
}

void draw_map_overlays(const EditorState& e) {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const MapView& v = e.view;
  const float s = e.ui_scale;
  dl->PushClipRect({v.area_left, v.area_top},
                   {v.area_left + v.area_width, v.area_top + v.area_height}, false);
  const auto& list = e.doc.scenario.aircraft;
  const ImU32 ink = im_colour(render::palette::ink);

  // The selected aircraft's start and target, bold: they are the drag handles.
  if (e.selected >= 0 && static_cast<std::size_t>(e.selected) < list.size()) {
    const AircraftDef& a = list[static_cast<std::size_t>(e.selected)];
    const ImVec2 st = im(to_screen(v, a.start)), t = im(to_screen(v, a.target));
    dl->AddLine(st, t, IM_COL32(34, 34, 38, 70), 1.0f * s);
    dl->AddCircle(st, 9.0f * s, ink, 20, 2.0f * s);
    dl->AddRect({t.x - 8 * s, t.y - 8 * s}, {t.x + 8 * s, t.y + 8 * s}, ink, 0.0f, 0, 2.0f * s);
    dl->AddText({t.x + 11 * s, t.y - 7 * s}, ink, (a.name + " target").c_str());
  }
  // Under the mouse: what a click would pick.
  const ImGuiIO& io = ImGui::GetIO();
  const ScreenPoint mouse{io.MousePos.x, io.MousePos.y};
  if (!io.WantCaptureMouse && contains(v, mouse) && e.map.drag == DragKind::none &&
      e.map.tool == Tool::select) {
    const MapHit hit = hit_test(e, mouse);
    if (hit.aircraft >= 0) {
      const AircraftDef& a = list[static_cast<std::size_t>(hit.aircraft)];
      Vec2 at = hit.kind == DragKind::start ? a.start : a.target;
      if (hit.kind == DragKind::aircraft) shown_position(e, static_cast<std::size_t>(hit.aircraft), at);
      dl->AddCircle(im(to_screen(v, at)), 12.0f * s, IM_COL32(31, 119, 180, 200), 24, 2.0f * s);
    }
  }
  // An aircraft being moved in flight: where it will be put, and from where.
  if (e.map.drag == DragKind::aircraft) {
    Vec2 from;
    if (shown_position(e, static_cast<std::size_t>(e.map.drag_aircraft), from)) {
      const ImVec2 a = im(to_screen(v, from)), b = im(to_screen(v, e.map.drag_to));
      dl->AddLine(a, b, IM_COL32(34, 34, 38, 160), 1.5f * s);
      dl->AddCircleFilled(b, 7.0f * s, im_colour(render::palette::cruising, 200), 20);
      dl->AddCircle(b, 7.0f * s, ink, 20, 1.5f * s);
      const std::string& name = list[static_cast<std::size_t>(e.map.drag_aircraft)].name;
      dl->AddText({b.x + 10 * s, b.y - 8 * s}, ink, ("move " + name + " here").c_str());
    }
  }
  // Adding: the start clicked so far and a rubber band to the cursor; a hint.
  if (e.map.tool == Tool::add_aircraft) {
    const char* hint = e.map.pending_start
                           ? "Adding aircraft: click its target  (Esc: stop adding)"
                           : "Adding aircraft: click its start  (Esc: stop adding)";
    const ImVec2 size = ImGui::CalcTextSize(hint);
    const ImVec2 at(v.left + (v.width - size.x) / 2, v.area_top + 10 * s);
    dl->AddRectFilled({at.x - 8 * s, at.y - 4 * s}, {at.x + size.x + 8 * s, at.y + size.y + 4 * s},
                      IM_COL32(34, 34, 38, 220), 4.0f * s);
    dl->AddText(at, IM_COL32(255, 255, 255, 255), hint);
  }
  if (e.map.pending_start) {
    const ImVec2 st = im(to_screen(v, *e.map.pending_start));
    dl->AddCircle(st, 7.0f * s, ink, 20, 2.5f * s);
    if (contains(v, mouse)) dl->AddLine(st, io.MousePos, IM_COL32(34, 34, 38, 160), 1.5f * s);
  }
  // The cursor's coordinates, rounded as a click there would place a point.
  if (e.map.cursor) {
    char text[64];
    const double step = e.map.snap && e.map.grid > 0 ? e.map.grid : display_step(v.pixels_per_metre);
    const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 6);
    std::snprintf(text, sizeof text, "x %.*f m   y %.*f m", decimals, (*e.map.cursor)[0], decimals,
                  (*e.map.cursor)[1]);
    const ImVec2 size = ImGui::CalcTextSize(text);
    const ImVec2 at(v.area_left + 8 * s, v.area_top + 8 * s);
    dl->AddRectFilled({at.x - 5 * s, at.y - 3 * s}, {at.x + size.x + 5 * s, at.y + size.y + 3 * s},
                      IM_COL32(255, 255, 255, 225), 3.0f * s);
    dl->AddText(at, ink, text);
  }
  dl->PopClipRect();
}

}  // namespace sidestep::editor
