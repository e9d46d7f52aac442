// Stand-in map drawing with ImGui's background draw list, used until render/ (the
// project's renderer) is merged. Kept in this one file so that it can be replaced.
#include <algorithm>
#include <cmath>

#include "imgui.h"
#include "map_draw.h"

namespace sidestep::editor {

namespace {

ImU32 mode_colour(Mode m, int alpha = 255) {
  switch (m) {
    case Mode::cruising: return IM_COL32(60, 130, 230, alpha);
    case Mode::avoiding: return IM_COL32(240, 150, 30, alpha);
    case Mode::blocking: return IM_COL32(220, 40, 40, alpha);
    case Mode::arrived: return IM_COL32(60, 170, 80, alpha);
  }
  return IM_COL32(128, 128, 128, alpha);
}

ImVec2 im(ScreenPoint p) { return {p.x, p.y}; }

void glyph(ImDrawList* dl, ImVec2 c, float heading, float size, ImU32 colour) {
  const float ch = std::cos(heading), sh = std::sin(heading);
  auto at = [&](float f, float s) {  // forward and sideways in px, screen y down
    return ImVec2(c.x + f * ch - s * sh, c.y - (f * sh + s * ch));
  };
  dl->AddTriangleFilled(at(size, 0), at(-0.6f * size, 0.6f * size), at(-0.6f * size, -0.6f * size),
                        colour);
}

}  // namespace

void draw_map(const EditorState& e) {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const MapView& v = e.view;
  const ImVec2 lo(v.left, v.top), hi(v.left + v.width, v.top + v.height);
  dl->PushClipRect(lo, hi, false);
  dl->AddRectFilled(lo, hi, IM_COL32(250, 250, 248, 255));

  // Grid: 1, 10 or 100 m apart, whichever is at least 25 px.
  double grid = 1.0;
  while (grid * v.pixels_per_metre < 25.0) grid *= 10.0;
  const Vec2 w0 = to_world(v, {v.left, v.top + v.height}), w1 = to_world(v, {v.left + v.width, v.top});
  for (double x = std::floor(w0[0] / grid) * grid; x <= w1[0]; x += grid) {
    const float sx = to_screen(v, {x, 0}).x;
    dl->AddLine({sx, lo.y}, {sx, hi.y}, std::abs(x) < 1e-9 ? IM_COL32(200, 200, 200, 255) : IM_COL32(232, 232, 232, 255));
  }
  for (double y = std::floor(w0[1] / grid) * grid; y <= w1[1]; y += grid) {
    const float sy = to_screen(v, {0, y}).y;
    dl->AddLine({lo.x, sy}, {hi.x, sy}, std::abs(y) < 1e-9 ? IM_COL32(200, 200, 200, 255) : IM_COL32(232, 232, 232, 255));
  }

  const Scenario& s = e.doc.scenario;
  const std::size_t n = s.aircraft.size();
  const float radius_px = static_cast<float>(s.model.radius * v.pixels_per_metre);
  const float glyph_px = std::clamp(radius_px * 0.6f, 4.0f, 12.0f);

  // Starts (circles), targets (squares) and the straight route between them.
  for (std::size_t i = 0; i < n; ++i) {
    const AircraftDef& a = s.aircraft[i];
    const bool sel = static_cast<int>(i) == e.selected;
    const ImVec2 ps = im(to_screen(v, a.start)), pt = im(to_screen(v, a.target));
    const ImU32 c = sel ? IM_COL32(20, 20, 20, 255) : IM_COL32(120, 120, 120, 255);
    dl->AddLine(ps, pt, IM_COL32(160, 160, 160, 90));
    dl->AddCircle(ps, 6.0f, c, 16, sel ? 2.5f : 1.5f);
    dl->AddRect({pt.x - 5, pt.y - 5}, {pt.x + 5, pt.y + 5}, c, 0.0f, 0, sel ? 2.5f : 1.5f);
    if (n <= 30) dl->AddText({ps.x + 8, ps.y - 8}, IM_COL32(60, 60, 60, 255), a.name.c_str());
  }

  // Runs: trails up to the moment shown, then the aircraft.
  const RunHistory& h = e.run.history;
  if (h.aircraft == static_cast<int>(n) && h.samples() > 0) {
    const std::size_t shown = shown_sample(e.run);
    const std::size_t trail_points = n > 50 ? 40 : 400;  // keep 1,000 aircraft fast
    const std::size_t stride = std::max<std::size_t>(1, (shown + 1) / trail_points);
    std::vector<ImVec2> line;
    auto trail = [&](const std::vector<float>& xs, const std::vector<float>& ys, std::size_t i,
                     ImU32 colour) {
      line.clear();
      const std::size_t first = n > 50 && shown > trail_points ? shown - trail_points : 0;
      for (std::size_t k = first; k < shown; k += (n > 50 ? 1 : stride))
        line.push_back(im(to_screen(v, {xs[k * n + i], ys[k * n + i]})));
      line.push_back(im(to_screen(v, {xs[shown * n + i], ys[shown * n + i]})));
      if (line.size() >= 2) dl->AddPolyline(line.data(), static_cast<int>(line.size()), colour, 0, 1.5f);
    };
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = shown * n + i;
      if (e.options.show_ghost && !h.ghost_x.empty()) {
        trail(h.ghost_x, h.ghost_y, i, IM_COL32(150, 150, 150, 80));
        glyph(dl, im(to_screen(v, {h.ghost_x[k], h.ghost_y[k]})), h.ghost_heading[k], glyph_px,
              mode_colour(h.ghost_mode[k], 70));
      }
      trail(h.x, h.y, i, mode_colour(h.mode[k], 140));
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = shown * n + i;
      const ImVec2 p = im(to_screen(v, {h.x[k], h.y[k]}));
      if (n <= 50) dl->AddCircle(p, radius_px * 0.5f, IM_COL32(90, 90, 90, 60), 32);
      glyph(dl, p, h.heading[k], glyph_px, mode_colour(h.mode[k]));
      if (static_cast<int>(i) == e.selected) dl->AddCircle(p, glyph_px + 4, IM_COL32(20, 20, 20, 255), 24, 2.0f);
    }
  }

  // The aircraft being added: its start, and a rubber band to the cursor.
  if (e.map.pending_start) {
    const ImVec2 ps = im(to_screen(v, *e.map.pending_start));
    dl->AddCircle(ps, 6.0f, IM_COL32(20, 120, 20, 255), 16, 2.5f);
    dl->AddLine(ps, ImGui::GetIO().MousePos, IM_COL32(20, 120, 20, 180), 1.5f);
  }
  dl->PopClipRect();
}

}  // namespace sidestep::editor
