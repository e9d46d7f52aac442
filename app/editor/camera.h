#pragma once
// The map's view: which world rectangle shows in which screen rectangle. World y
// points up, screen y down.
#include "core/params.h"

namespace sidestep::editor {

struct ScreenPoint {
  float x = 0.0f, y = 0.0f;  // px, from the window's top left
};

struct MapView {
  Vec2 center{0.0, 0.0};          // m, world point at the middle of the map
  double pixels_per_metre = 20.0;
  float left = 0.0f, top = 0.0f, width = 1.0f, height = 1.0f;  // px, where the world maps to
  // px, the whole map area (the renderer may keep a legend column beside the scene)
  float area_left = 0.0f, area_top = 0.0f, area_width = 1.0f, area_height = 1.0f;
};

ScreenPoint to_screen(const MapView& v, Vec2 world);
Vec2 to_world(const MapView& v, ScreenPoint p);
// Inside the map area (where mouse input belongs to the map).
bool contains(const MapView& v, ScreenPoint p);
// Frame every start and target with a margin.
void fit(MapView& v, const Scenario& s);
// Zoom by factor keeping the world point under p fixed.
void zoom_at(MapView& v, ScreenPoint p, double factor);

}  // namespace sidestep::editor
