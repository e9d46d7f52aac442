#pragma once
// Triangles in framebuffer pixels, built on the CPU and drawn in one call (the way
// Dear ImGui's ImDrawList works). Lines are thin quads: core profile has no wide lines.
// Edges are antialiased like ImGui's: a 1 px fringe fading to transparent (cheap on
// llvmpipe, unlike multisampling).
#include <cstdint>
#include <string_view>
#include <vector>

#include "camera.h"
#include "palette.h"

namespace sidestep::render {

class FontAtlas;

struct Vertex {
  float x, y;     // pixels, from the framebuffer's top left
  float u, v;     // atlas coordinates; the atlas's white texel for untextured shapes
  std::uint32_t colour;  // RGBA8, little-endian r first
};

enum class Align { left, center, right };

class DrawList {
 public:
  explicit DrawList(const FontAtlas& font);

  void clear() { vertices_.clear(); }
  // Fringe antialiasing on (default) or off (e.g. thousands of thin trails).
  void set_antialias(bool on) { antialias_ = on; }
  bool antialias() const { return antialias_; }
  const std::vector<Vertex>& vertices() const { return vertices_; }

  void triangle(Point a, Point b, Point c, Rgba colour);
  // A polygon that is star-shaped from its first point (filled as a fan from it).
  void polygon(const Point* points, int count, Rgba colour);
  void rect(Point min, Point max, Rgba colour);
  void rect_outline(Point min, Point max, float width, Rgba colour);
  void line(Point a, Point b, float width, Rgba colour);
  void dashed_line(Point a, Point b, float width, float dash, float gap, Rgba colour);
  void disc(Point c, float radius, Rgba colour);
  void circle(Point c, float radius, float width, Rgba colour);
  // A band between radii r0 < r1 over screen angles a0..a1 (rad, counter-clockwise
  // as seen on screen, i.e. world angles).
  void annular_sector(Point c, float r0, float r1, float a0, float a1, Rgba colour);
  // An arrow from `from` along the world angle `angle` (rad, y up), length in pixels.
  void arrow(Point from, double angle, float length, float width, Rgba colour, bool dashed = false);
  // An aircraft glyph: a dart of `size` pixels pointing along the world angle.
  void aircraft(Point c, double angle, float size, Rgba fill, Rgba outline);
  // Text with its baseline at y; size is the pixel height of one of the atlas's sizes.
  // Returns the advance width in pixels.
  float text(Point at, std::string_view utf8, int size, Rgba colour, Align align = Align::left);
  float text_width(std::string_view utf8, int size) const;
  const FontAtlas& font() const { return font_; }

 private:
  void push(Point p, Rgba c);
  void raw_triangle(Point a, Point b, Point c, Rgba colour);
  // A band between radii r0 and r1 over a0..a1, colours at the inner and outer edge.
  void band(Point c, float r0, float r1, float a0, float a1, Rgba inner, Rgba outer);
  void push(float x, float y, float u, float v, Rgba c);
  const FontAtlas& font_;
  std::vector<Vertex> vertices_;
  float white_u_, white_v_;
  bool antialias_ = true;
};

}  // namespace sidestep::render
