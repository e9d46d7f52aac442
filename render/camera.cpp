#include "camera.h"

#include <algorithm>

namespace sidestep::render {

void Bounds::add(double x, double y) {
  if (empty) {
    min_x = max_x = x, min_y = max_y = y, empty = false;
    return;
  }
  min_x = std::min(min_x, x), max_x = std::max(max_x, x);
  min_y = std::min(min_y, y), max_y = std::max(max_y, y);
}

Point to_pixel(const Camera& c, const Viewport& vp, double x, double y) {
  const double s = c.pixels_per_metre;
  return {static_cast<float>(vp.x + 0.5 * vp.width + (x - c.center_x) * s),
          static_cast<float>(vp.y + 0.5 * vp.height - (y - c.center_y) * s)};
}

void to_world(const Camera& c, const Viewport& vp, Point p, double& x, double& y) {
  const double s = c.pixels_per_metre;
  x = c.center_x + (p.x - vp.x - 0.5 * vp.width) / s;
  y = c.center_y - (p.y - vp.y - 0.5 * vp.height) / s;
}

Camera fit_camera(const Bounds& b, const Viewport& vp, int margin_px) {
  Camera c;
  if (b.empty) return c;
  c.center_x = 0.5 * (b.min_x + b.max_x);
  c.center_y = 0.5 * (b.min_y + b.max_y);
  const double w = std::max(b.max_x - b.min_x, 1e-6), h = std::max(b.max_y - b.min_y, 1e-6);
  const double room_w = std::max(1, vp.width - 2 * margin_px);
  const double room_h = std::max(1, vp.height - 2 * margin_px);
  c.pixels_per_metre = std::min(room_w / w, room_h / h);
  return c;
}

int fit_margin(const Viewport& vp) {
  return std::clamp(std::min(vp.width, vp.height) / 14, 4, 40);
}

void zoom_about(Camera& c, const Viewport& vp, Point pixel, double factor) {
  double wx = 0, wy = 0;
  to_world(c, vp, pixel, wx, wy);
  c.pixels_per_metre *= factor;
  // Keep (wx, wy) under the pixel: solve to_pixel(wx, wy) == pixel for the centre.
  c.center_x = wx - (pixel.x - vp.x - 0.5 * vp.width) / c.pixels_per_metre;
  c.center_y = wy + (pixel.y - vp.y - 0.5 * vp.height) / c.pixels_per_metre;
}

void pan_pixels(Camera& c, double dx, double dy) {
  c.center_x -= dx / c.pixels_per_metre;
  c.center_y += dy / c.pixels_per_metre;
}

}  // namespace sidestep::render
