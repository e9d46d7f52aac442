#include "legend.h"

#include <algorithm>
#include <vector>

#include "core/step_output.h"

namespace sidestep::render {

namespace {

constexpr float kRow = 20.0f, kPad = 6.0f, kSwatch = 24.0f, kGap = 18.0f;
constexpr int kText = 14;

enum class Swatch { glyph, start, target, dashed, circle, arrow_dashed, arrow, band };

struct Entry {
  Swatch swatch;
  const char* text;
  Rgba colour;
};

std::vector<Entry> entries(const LegendItems& it) {
  std::vector<Entry> e;
  if (it.modes) {
    e.push_back({Swatch::glyph, "cruising", palette::cruising});
    e.push_back({Swatch::glyph, "avoiding", palette::avoiding});
    e.push_back({Swatch::glyph, "blocking", palette::blocking});
    e.push_back({Swatch::glyph, "arrived", palette::arrived});
  }
  if (it.ghost) e.push_back({Swatch::glyph, "other run", with_alpha(palette::ghost, 140)});
  if (it.markers) {
    e.push_back({Swatch::start, "start", palette::ink});
    e.push_back({Swatch::target, "target", palette::ink});
  }
  if (it.safety_radius) e.push_back({Swatch::circle, "r/2 (never overlap)", palette::muted});
  if (it.pair_line) e.push_back({Swatch::dashed, "opinions active", palette::pair_line});
  if (it.headings) {
    e.push_back({Swatch::arrow_dashed, "desired \xCE\xB8*", palette::desired});
    e.push_back({Swatch::arrow, "opinion-guided \xCE\xB8n", palette::nominal});
    e.push_back({Swatch::arrow, "safe \xCE\xB8s", palette::safe});
  }
  if (it.nominal_arrow && !it.headings)
    e.push_back({Swatch::arrow, "opinion-guided heading \xCE\xB8n", palette::nominal});
  if (it.arcs) {
    e.push_back({Swatch::band, "safe headings", with_alpha(palette::safe_arc, 170)});
    e.push_back({Swatch::band, "unsafe, filter turns left", palette::unsafe_plus});
    e.push_back({Swatch::band, "unsafe, filter turns right", palette::unsafe_minus});
  }
  return e;
}

float entry_width(const FontAtlas& font, const Entry& e) {
  return kSwatch + 5.0f + text_width(font, e.text, kText);
}

// Calls place(entry, x, row) for each entry, wrapping at width; returns the rows.
template <class Place>
int layout(const FontAtlas& font, const std::vector<Entry>& es, float width, Place place) {
  float x = kPad;
  int row = 0;
  for (const Entry& e : es) {
    const float w = entry_width(font, e);
    if (x > kPad && x + w > width - kPad) x = kPad, ++row;
    place(e, x, row);
    x += w + kGap;
  }
  return es.empty() ? 0 : row + 1;
}

void swatch(DrawList& out, const Entry& e, Point l) {
  const Point c{l.x + 0.5f * kSwatch, l.y}, r{l.x + kSwatch, l.y};
  switch (e.swatch) {
    case Swatch::glyph: out.aircraft(c, 0.0, 14.0f, e.colour, palette::background); break;
    case Swatch::start: out.circle(c, 5.0f, 2.0f, e.colour); break;
    case Swatch::target: out.rect_outline({c.x - 5, c.y - 5}, {c.x + 5, c.y + 5}, 2.0f, e.colour); break;
    case Swatch::circle: out.circle(c, 7.0f, 1.5f, e.colour); break;
    case Swatch::dashed: out.dashed_line(l, r, 1.5f, 6.0f, 4.0f, e.colour); break;
    case Swatch::arrow_dashed: out.arrow(l, 0.0, kSwatch, 1.5f, e.colour, true); break;
    case Swatch::arrow: out.arrow(l, 0.0, kSwatch, 2.0f, e.colour); break;
    case Swatch::band: out.rect({l.x, l.y - 3.0f}, {r.x, l.y + 3.0f}, e.colour); break;
  }
}

}  // namespace

float legend_height(const FontAtlas& font, float width, const LegendItems& items) {
  const int rows = layout(font, entries(items), width, [](const Entry&, float, int) {});
  return rows == 0 ? 0.0f : 2 * kPad + kRow * static_cast<float>(rows) - 4;
}

void paint_legend(DrawList& out, Point min, float width, const LegendItems& items) {
  layout(out.font(), entries(items), width, [&](const Entry& e, float x, int row) {
    const float cy = min.y + kPad + kRow * (static_cast<float>(row) + 0.5f) - 2;
    swatch(out, e, {min.x + x, cy});
    out.text({min.x + x + kSwatch + 5, cy + 5}, e.text, kText, palette::ink);
  });
}

}  // namespace sidestep::render
