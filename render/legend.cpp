#include "legend.h"

#include <algorithm>

#include "core/simulation.h"

namespace sidestep::render {

namespace {
constexpr float kRow = 19.0f, kPad = 8.0f, kSwatch = 26.0f;
constexpr int kText = 14;
}  // namespace

Point paint_legend(DrawList& out, Point at, const LegendItems& it) {
  // Measure first: rows and the widest label.
  struct Row {
    int kind;
    const char* text;
    Rgba colour;
  };
  std::vector<Row> rows;
  if (it.modes) {
    rows.push_back({0, "cruising", palette::cruising});
    rows.push_back({0, "avoiding", palette::avoiding});
    rows.push_back({0, "blocking", palette::blocking});
    rows.push_back({0, "arrived", palette::arrived});
  }
  if (it.ghost) rows.push_back({0, "other run", with_alpha(palette::ghost, 140)});
  if (it.markers) {
    rows.push_back({1, "start", palette::ink});
    rows.push_back({2, "target", palette::ink});
  }
  if (it.pair_line) rows.push_back({3, "opinions active", palette::pair_line});
  if (it.headings) {
    rows.push_back({4, "desired \xCE\xB8*", palette::desired});
    rows.push_back({5, "opinion-guided \xCE\xB8n", palette::nominal});
    rows.push_back({5, "safe \xCE\xB8s", palette::safe});
  }
  if (it.arcs) {
    rows.push_back({6, "safe headings", with_alpha(palette::safe_arc, 150)});
    rows.push_back({6, "unsafe: filter turns left", palette::unsafe_plus});
    rows.push_back({6, "unsafe: filter turns right", palette::unsafe_minus});
  }
  float text_w = 0.0f;
  for (const Row& r : rows) text_w = std::max(text_w, out.text_width(r.text, kText));
  const Point size{2 * kPad + kSwatch + 6 + text_w, 2 * kPad + kRow * static_cast<float>(rows.size()) - 4};
  out.rect(at, {at.x + size.x, at.y + size.y}, palette::panel);
  out.rect_outline(at, {at.x + size.x, at.y + size.y}, 1.0f, palette::grid);

  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    const float cy = at.y + kPad + kRow * (static_cast<float>(k) + 0.5f) - 2;
    const Point c{at.x + kPad + 0.5f * kSwatch, cy};
    const Point l{at.x + kPad, cy}, e{at.x + kPad + kSwatch, cy};
    switch (r.kind) {
      case 0: out.aircraft(c, 0.0, 14.0f, r.colour, palette::background); break;
      case 1: out.circle(c, 5.0f, 2.0f, r.colour); break;
      case 2: out.rect_outline({c.x - 5, c.y - 5}, {c.x + 5, c.y + 5}, 2.0f, r.colour); break;
      case 3: out.dashed_line(l, e, 1.5f, 6.0f, 4.0f, r.colour); break;
      case 4: out.arrow(l, 0.0, kSwatch, 1.5f, r.colour, true); break;
      case 5: out.arrow(l, 0.0, kSwatch, 2.0f, r.colour); break;
      case 6: out.rect({l.x, cy - 3.5f}, {e.x, cy + 3.5f}, r.colour); break;
      default: break;
    }
    out.text({at.x + kPad + kSwatch + 6, cy + 5}, r.text, kText, palette::ink);
  }
  return size;
}

}  // namespace sidestep::render
