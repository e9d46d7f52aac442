#include "camera.h"

#include <algorithm>
#include <cmath>

namespace sidestep::editor {

ScreenPoint to_screen(const MapView& v, Vec2 w) {
  const double s = v.pixels_per_metre;
  return {static_cast<float>(v.left + v.width * 0.5 + (w[0] - v.center[0]) * s),
          static_cast<float>(v.top + v.height * 0.5 - (w[1] - v.center[1]) * s)};
}

Vec2 to_world(const MapView& v, ScreenPoint p) {
  const double s = v.pixels_per_metre;
  return {v.center[0] + (p.x - v.left - v.width * 0.5) / s,
          v.center[1] - (p.y - v.top - v.height * 0.5) / s};
}

bool contains(const MapView& v, ScreenPoint p) {
  return p.x >= v.area_left && p.x < v.area_left + v.area_width && p.y >= v.area_top &&
         p.y < v.area_top + v.area_height;
}

void fit(MapView& v, const Scenario& s) {
  if (s.aircraft.empty()) {
    v.center = {0.0, 0.0};
    v.pixels_per_metre = std::min(v.width, v.height) / 30.0;
    return;
  }
  double lo[2] = {s.aircraft[0].start[0], s.aircraft[0].start[1]};
  double hi[2] = {lo[0], lo[1]};
  for (const AircraftDef& a : s.aircraft) {
    for (const Vec2& p : {a.start, a.target}) {
      for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
    }
  }
  const double margin = 3.0 * s.model.radius;  // m, room for the markers
  const double w = hi[0] - lo[0] + 2 * margin, h = hi[1] - lo[1] + 2 * margin;
  v.center = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2};
  v.pixels_per_metre = std::max(1e-3, std::min(v.width / w, v.height / h));
}

void zoom_at(MapView& v, ScreenPoint p, double factor) {
  const Vec2 before = to_world(v, p);
  v.pixels_per_metre = std::clamp(v.pixels_per_metre * factor, 1e-3, 1e5);
  const Vec2 after = to_world(v, p);
  v.center[0] += before[0] - after[0];
  v.center[1] += before[1] - after[1];
}

}  // namespace sidestep::editor
