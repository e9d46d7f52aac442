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

void DrawList::raw_triangle(Point a, Point b, Point c, Rgba colour) {
  push(a, colour), push(b, colour), push(c, colour);
}

void DrawList::triangle(Point a, Point b, Point c, Rgba colour) {
  const Point pts[3] = {a, b, c};
  polygon(pts, 3, colour);
}

void DrawList::polygon(const Point* p, int n, Rgba colour) {
  if (n < 3) return;
  if (!antialias_) {
    for (int k = 1; k + 1 < n; ++k) raw_triangle(p[0], p[k], p[k + 1], colour);
    return;
  }
  // Outward vertex normals (ImGui's AddConvexPolyFilled): the fill shrinks by half a
  // pixel, the fringe grows by half a pixel and fades out.
  float area = 0.0f;
  for (int k = 0; k < n; ++k) {
    const Point a = p[k], b = p[(k + 1) % n];
    area += a.x * b.y - b.x * a.y;
  }
  const float side = area > 0.0f ? 1.0f : -1.0f;
  constexpr int kMax = 16;
  if (n > kMax) return;
  Point edge_normal[kMax], inner[kMax], outer[kMax];
  for (int k = 0; k < n; ++k) {
    const Point a = p[k], b = p[(k + 1) % n];
    const float dx = b.x - a.x, dy = b.y - a.y;
    const float len = std::max(std::sqrt(dx * dx + dy * dy), 1e-6f);
    edge_normal[k] = {side * dy / len, -side * dx / len};
  }
  for (int k = 0; k < n; ++k) {
    const Point n0 = edge_normal[(k + n - 1) % n], n1 = edge_normal[k];
    float mx = 0.5f * (n0.x + n1.x), my = 0.5f * (n0.y + n1.y);
    const float d2 = std::max(mx * mx + my * my, 0.2f);  // limit the miter at sharp tips
    mx /= d2, my /= d2;
    inner[k] = {p[k].x - 0.5f * mx, p[k].y - 0.5f * my};
    outer[k] = {p[k].x + 0.5f * mx, p[k].y + 0.5f * my};
  }
  const Rgba clear = with_alpha(colour, 0);
  for (int k = 1; k + 1 < n; ++k) raw_triangle(inner[0], inner[k], inner[k + 1], colour);
  for (int k = 0; k < n; ++k) {
    const int m = (k + 1) % n;
    push(inner[k], colour), push(inner[m], colour), push(outer[m], clear);
    push(inner[k], colour), push(outer[m], clear), push(outer[k], clear);
  }
}

void DrawList::rect(Point lo, Point hi, Rgba colour) {
  raw_triangle(lo, {hi.x, lo.y}, hi, colour);
  raw_triangle(lo, hi, {lo.x, hi.y}, colour);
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
  const float ux = -dy / len, uy = dx / len;  // unit normal
  const auto quad = [&](float h0, float h1, Rgba c0, Rgba c1) {
    const Point a0{a.x + ux * h0, a.y + uy * h0}, b0{b.x + ux * h0, b.y + uy * h0};
    const Point a1{a.x + ux * h1, a.y + uy * h1}, b1{b.x + ux * h1, b.y + uy * h1};
    push(a0, c0), push(b0, c0), push(b1, c1);
    push(a0, c0), push(b1, c1), push(a1, c1);
  };
  if (!antialias_) {
    quad(-0.5f * width, 0.5f * width, colour, colour);
    return;
  }
  if (width < 1.0f)  // thinner than a pixel: a 1 px line, fainter
    colour.a = static_cast<std::uint8_t>(colour.a * std::max(width, 0.0f)), width = 1.0f;
  const float core = 0.5f * width - 0.5f, edge = 0.5f * width + 0.5f;
  const Rgba clear = with_alpha(colour, 0);
  if (core > 0.0f) quad(-core, core, colour, colour);
  quad(core, edge, colour, clear);
  quad(-core, -edge, colour, clear);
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
  const float core = antialias_ ? std::max(0.0f, radius - 0.5f) : radius;
  const int n = circle_segments(radius);
  for (int k = 0; k < n; ++k) {
    const float a0 = kTau * static_cast<float>(k) / static_cast<float>(n);
    const float a1 = kTau * static_cast<float>(k + 1) / static_cast<float>(n);
    raw_triangle(c, {c.x + core * std::cos(a0), c.y + core * std::sin(a0)},
                 {c.x + core * std::cos(a1), c.y + core * std::sin(a1)}, colour);
  }
  if (antialias_) band(c, core, radius + 0.5f, 0.0f, kTau, colour, with_alpha(colour, 0));
}

void DrawList::circle(Point c, float radius, float width, Rgba colour) {
  annular_sector(c, std::max(0.0f, radius - 0.5f * width), radius + 0.5f * width, 0.0f, kTau,
                 colour);
}

void DrawList::band(Point c, float r0, float r1, float a0, float a1, Rgba inner, Rgba outer) {
  const float span = a1 - a0;
  if (span <= 0.0f || r1 <= r0) return;
  const int n = std::max(2, static_cast<int>(circle_segments(r1) * span / kTau) + 1);
  for (int k = 0; k < n; ++k) {
    const float t0 = a0 + span * static_cast<float>(k) / static_cast<float>(n);
    const float t1 = a0 + span * static_cast<float>(k + 1) / static_cast<float>(n);
    const Point d0 = direction(t0), d1 = direction(t1);
    const Point i0 = along(c, d0, r0), o0 = along(c, d0, r1), i1 = along(c, d1, r0),
                o1 = along(c, d1, r1);
    push(i0, inner), push(o0, outer), push(o1, outer);
    push(i0, inner), push(o1, outer), push(i1, inner);
  }
}

void DrawList::annular_sector(Point c, float r0, float r1, float a0, float a1, Rgba colour) {
  if (!antialias_) {
    band(c, r0, r1, a0, a1, colour, colour);
    return;
  }
  if (r1 - r0 < 1.0f) {  // thinner than a pixel: fainter, one pixel wide
    const float mid = 0.5f * (r0 + r1);
    colour.a = static_cast<std::uint8_t>(colour.a * std::max(r1 - r0, 0.0f));
    r0 = mid - 0.5f, r1 = mid + 0.5f;
  }
  const Rgba clear = with_alpha(colour, 0);
  band(c, std::max(0.0f, r0 - 0.5f), r0 + 0.5f, a0, a1, clear, colour);
  band(c, r0 + 0.5f, r1 - 0.5f, a0, a1, colour, colour);
  band(c, r1 - 0.5f, r1 + 0.5f, a0, a1, colour, clear);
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
  // Star-shaped from the notch: filled as a fan from it.
  const Point outline_pts[4] = {notch_o, right_o, nose_o, left_o};
  const Point fill_pts[4] = {notch, right, nose, left};
  if (outline.a > 0) polygon(outline_pts, 4, outline);
  polygon(fill_pts, 4, fill);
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
