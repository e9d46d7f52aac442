#pragma once
// Where the world (metres, y up) lands on the screen (pixels, y down from the top
// left of the framebuffer). The editor pans and zooms by changing a Camera.
#include <vector>

namespace sidestep::render {

struct Point {
  float x = 0.0f, y = 0.0f;
};

// A rectangle of the framebuffer in pixels, origin at its top left.
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;
};

struct Camera {
  double center_x = 0.0, center_y = 0.0;  // m, the world point at the viewport's centre
  double pixels_per_metre = 10.0;
};

// World bounds in metres.
struct Bounds {
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
  bool empty = true;
  void add(double x, double y);
};

Point to_pixel(const Camera& c, const Viewport& vp, double x, double y);
void to_world(const Camera& c, const Viewport& vp, Point pixel, double& x, double& y);

// The camera that shows b inside vp with margin_px pixels free on every side.
Camera fit_camera(const Bounds& b, const Viewport& vp, int margin_px);

// A margin that suits the viewport: about 7% of its smaller side, 4 to 40 pixels.
int fit_margin(const Viewport& vp);

// Zoom by factor keeping the world point under `pixel` fixed (mouse-wheel zoom).
void zoom_about(Camera& c, const Viewport& vp, Point pixel, double factor);
// Move the view by a drag of (dx, dy) pixels.
void pan_pixels(Camera& c, double dx, double dy);

}  // namespace sidestep::render
