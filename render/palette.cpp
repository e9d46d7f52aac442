#include "palette.h"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace sidestep::render {

namespace {
// Chosen apart from the mode colours (blue, orange, red, grey) they sit beside, and
// dark enough for labels on paper white (tests/test_palette.cpp checks both).
constexpr Rgba kSeries[] = {{34, 34, 38, 255},   {140, 86, 75, 255}, {168, 50, 140, 255},
                            {0, 118, 128, 255},  {108, 108, 0, 255}, {128, 83, 169, 255},
                            {30, 122, 30, 255},  {96, 96, 96, 255}};

double linear(std::uint8_t channel) {
  const double c = channel / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

std::uint8_t mix(std::uint8_t from, std::uint8_t to, double f) {
  return static_cast<std::uint8_t>(std::lround(from + (to - from) * f));
}
}  // namespace

double relative_luminance(Rgba c) {
  return 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b);
}

double contrast_ratio(Rgba a, Rgba b) {
  const double la = relative_luminance(a), lb = relative_luminance(b);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

Rgba legible_on(Rgba c, Rgba bg, double ratio) {
  const std::uint8_t to = relative_luminance(bg) < 0.18 ? 255 : 0;  // 0.18: equal contrast to both
  for (int k = 0; k <= 100; ++k) {
    const double f = k / 100.0;
    const Rgba m{mix(c.r, to, f), mix(c.g, to, f), mix(c.b, to, f), c.a};
    if (contrast_ratio(m, bg) >= ratio) return m;
  }
  return {to, to, to, c.a};
}

Rgba series_colour(std::size_t i) { return kSeries[i % std::size(kSeries)]; }

Rgba series_colour_on_dark(std::size_t i) {
  const Rgba c = series_colour(i);
  return legible_on(c, palette::dark_panel,
                    std::max(kLabelContrast, contrast_ratio(c, palette::background)));
}

}  // namespace sidestep::render
