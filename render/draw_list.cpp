#include "draw_list.h"

#include <algorithm>
#include <cmath>

#include "font_atlas.h"

namespace sidestep::render {

namespace {

constexpr float kTau = 6.28318530717958647692f;

std::uint32_t pack(Rgba c) {
  return static_cast<std::uint32_t>(c.r) | static_cast<std::uint32_t>(c.g) << 8 |
         static_cast<std::uint32_t>(c.b) << 16 | static_cast<std::uint32_t>(c.a) << 24;
}

// Screen direction of a world angle (y flips).
Point direction(double angle) {
  return {static_cast<float>(std::cos(angle)), static_cast<float>(-std::sin(angle))};
}

Point along(Point p, Point d, float t) { return {p.x + d.x * t, p.y + d.y * t}; }

int circle_segments(float radius) {
  return std::clamp(static_cast<int>(radius * 0.8f), 12, 96);
}

}  // namespace

DrawList::DrawList(const FontAtlas& font)
    : font_(font), white_u_(font.white_u()), white_v_(font.white_v()) {}

void DrawList::push(float x, float y, float u, float v, Rgba c) {
  vertices_.push_back({x, y, u, v, pack(c)});
}

void DrawList::push(Point p, Rgba c) { push(p.x, p.y, white_u_, white_v_, c); }

void DrawList::triangle(Point a, Point b, Point c, Rgba colour) {
  push(a, colour), push(b, colour), push(c, colour);
}

void DrawList::rect(Point lo, Point hi, Rgba colour) {
  triangle(lo, {hi.x, lo.y}, hi, colour);
  triangle(lo, hi, {lo.x, hi.y}, colour);
}

void DrawList::rect_outline(Point lo, Point hi, float w, Rgba colour) {
  rect(lo, {hi.x, lo.y + w}, colour);
  rect({lo.x, hi.y - w}, hi, colour);
  rect({lo.x, lo.y + w}, {lo.x + w, hi.y - w}, colour);
  rect({hi.x - w, lo.y + w}, {hi.x, hi.y - w}, colour);
}

void DrawList::line(Point a, Point b, float width, Rgba colour) {
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (len <= 1e-6f) return;
  const float nx = -dy / len * 0.5f * width, ny = dx / len * 0.5f * width;
  const Point p0{a.x + nx, a.y + ny}, p1{b.x + nx, b.y + ny}, p2{b.x - nx, b.y - ny},
      p3{a.x - nx, a.y - ny};
  triangle(p0, p1, p2, colour);
  triangle(p0, p2, p3, colour);
}

void DrawList::dashed_line(Point a, Point b, float width, float dash, float gap, Rgba colour) {
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float len = std::sqrt(dx * dx + dy * dy);
  if (len <= 1e-6f) return;
  const Point d{dx / len, dy / len};
  for (float t = 0.0f; t < len; t += dash + gap)
    line(along(a, d, t), along(a, d, std::min(t + dash, len)), width, colour);
}

void DrawList::disc(Point c, float radius, Rgba colour) {
  const int n = circle_segments(radius);
  for (int k = 0; k < n; ++k) {
    const float a0 = kTau * static_cast<float>(k) / static_cast<float>(n);
    const float a1 = kTau * static_cast<float>(k + 1) / static_cast<float>(n);
    triangle(c, {c.x + radius * std::cos(a0), c.y + radius * std::sin(a0)},
             {c.x + radius * std::cos(a1), c.y + radius * std::sin(a1)}, colour);
  }
}

void DrawList::circle(Point c, float radius, float width, Rgba colour) {
  annular_sector(c, std::max(0.0f, radius - 0.5f * width), radius + 0.5f * width, 0.0f, kTau,
                 colour);
}

void DrawList::annular_sector(Point c, float r0, float r1, float a0, float a1, Rgba colour) {
  const float span = a1 - a0;
  if (span <= 0.0f) return;
  const int n = std::max(2, static_cast<int>(circle_segments(r1) * span / kTau) + 1);
  for (int k = 0; k < n; ++k) {
    const float t0 = a0 + span * static_cast<float>(k) / static_cast<float>(n);
    const float t1 = a0 + span * static_cast<float>(k + 1) / static_cast<float>(n);
    const Point d0 = direction(t0), d1 = direction(t1);
    const Point i0 = along(c, d0, r0), o0 = along(c, d0, r1), i1 = along(c, d1, r0),
                o1 = along(c, d1, r1);
    triangle(i0, o0, o1, colour);
    triangle(i0, o1, i1, colour);
  }
}

void DrawList::arrow(Point from, double angle, float length, float width, Rgba colour,
                     bool dashed) {
  const Point d = direction(angle);
  const float head = std::max(3.0f * width, 6.0f);
  const Point tip = along(from, d, length);
  const Point base = along(from, d, length - head);
  if (dashed)
    dashed_line(from, base, width, 4.0f, 3.0f, colour);
  else
    line(from, base, width, colour);
  const Point n{-d.y, d.x};
  triangle(tip, along(base, n, 0.55f * head), along(base, n, -0.55f * head), colour);
}

void DrawList::aircraft(Point c, double angle, float size, Rgba fill, Rgba outline) {
  // A dart: nose ahead, two wing tips behind, a notch at the tail.
  const Point d = direction(angle), n{-d.y, d.x};
  const float s = size * 0.5f;
  const Point nose = along(c, d, 1.1f * s);
  const Point left = along(along(c, d, -0.8f * s), n, 0.8f * s);
  const Point right = along(along(c, d, -0.8f * s), n, -0.8f * s);
  const Point notch = along(c, d, -0.35f * s);
  const float o = std::max(1.0f, 0.14f * size);  // outline thickness
  const Point nose_o = along(c, d, 1.1f * s + 1.6f * o);
  const Point left_o = along(along(c, d, -0.8f * s - o), n, 0.8f * s + 1.3f * o);
  const Point right_o = along(along(c, d, -0.8f * s - o), n, -0.8f * s - 1.3f * o);
  const Point notch_o = along(c, d, -0.35f * s - o);
  triangle(nose_o, left_o, notch_o, outline);
  triangle(nose_o, notch_o, right_o, outline);
  triangle(nose, left, notch, fill);
  triangle(nose, notch, right, fill);
}

float DrawList::text_width(std::string_view s, int size) const {
  return render::text_width(font_, s, size);
}

float DrawList::text(Point at, std::string_view s, int size, Rgba colour, Align align) {
  const float width = text_width(s, size);
  float x = std::round(at.x - (align == Align::center ? 0.5f * width
                               : align == Align::right ? width : 0.0f));
  const float y = std::round(at.y);
  for (std::size_t i = 0; i < s.size();) {
    const GlyphQuad g = font_.glyph(next_code_point(s, i), size);
    if (g.x1 > g.x0) {
      const float x0 = x + g.x0, x1 = x + g.x1, y0 = y + g.y0, y1 = y + g.y1;
      push(x0, y0, g.u0, g.v0, colour), push(x1, y0, g.u1, g.v0, colour),
          push(x1, y1, g.u1, g.v1, colour);
      push(x0, y0, g.u0, g.v0, colour), push(x1, y1, g.u1, g.v1, colour),
          push(x0, y1, g.u0, g.v1, colour);
    }
    x += g.advance;
  }
  return width;
}

}  // namespace sidestep::render
