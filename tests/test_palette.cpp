// Every aircraft colour is legible on the light map and on the editor's dark panels:
// WCAG 2 contrast ratios, computed, against both backgrounds.
#include <gtest/gtest.h>

#include <cstdlib>

#include "render/palette.h"

namespace {

using namespace sidestep::render;

TEST(Palette, ContrastRatioMatchesWcagReferenceValues) {
  EXPECT_DOUBLE_EQ(contrast_ratio({0, 0, 0, 255}, {255, 255, 255, 255}), 21.0);
  EXPECT_DOUBLE_EQ(contrast_ratio({90, 90, 90, 255}, {90, 90, 90, 255}), 1.0);
  // #767676 on white is the classic 4.54:1, the lightest grey that passes AA.
  EXPECT_NEAR(contrast_ratio({118, 118, 118, 255}, {255, 255, 255, 255}), 4.54, 0.01);
  EXPECT_NEAR(contrast_ratio({119, 119, 119, 255}, {255, 255, 255, 255}), 4.48, 0.01);
  EXPECT_EQ(contrast_ratio({10, 20, 30, 255}, {200, 100, 50, 255}),
            contrast_ratio({200, 100, 50, 255}, {10, 20, 30, 255}));
}

TEST(Palette, EveryAircraftColourIsLegibleOnTheMapAndOnTheDarkPanels) {
  for (std::size_t i = 0; i < 8; ++i) {
    const Rgba map = series_colour(i), dark = series_colour_on_dark(i);
    EXPECT_GE(contrast_ratio(map, palette::background), kLabelContrast) << "A" << i + 1 << " on the map";
    EXPECT_GE(contrast_ratio(map, palette::panel), kLabelContrast) << "A" << i + 1 << " in the plot box";
    EXPECT_GE(contrast_ratio(dark, palette::dark_panel), kLabelContrast) << "A" << i + 1 << " on the panels";
    // The panel tone is the map colour lightened (same hue family), never darker.
    EXPECT_GE(dark.r, map.r);
    EXPECT_GE(dark.g, map.g);
    EXPECT_GE(dark.b, map.b);
  }
  // Labels stay apart from each other on the panels (sum of channel differences).
  for (std::size_t i = 0; i < 8; ++i)
    for (std::size_t j = i + 1; j < 8; ++j) {
      const Rgba a = series_colour_on_dark(i), b = series_colour_on_dark(j);
      EXPECT_GT(std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b), 40)
          << "A" << i + 1 << " and A" << j + 1;
    }
}

TEST(Palette, LegibleOnReachesTheRatioOnBothBackgroundsAndKeepsGoodColours) {
  for (int r = 0; r < 256; r += 51)
    for (int g = 0; g < 256; g += 51)
      for (int b = 0; b < 256; b += 51) {
        const Rgba c{static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g), static_cast<std::uint8_t>(b), 200};
        for (const Rgba bg : {palette::background, palette::dark_panel}) {
          const Rgba m = legible_on(c, bg, kLabelContrast);
          EXPECT_GE(contrast_ratio(m, bg), kLabelContrast) << r << "," << g << "," << b;
          EXPECT_EQ(m.a, 200);
          if (contrast_ratio(c, bg) >= kLabelContrast) {
            EXPECT_EQ(m.r + m.g * 256 + m.b * 65536, r + g * 256 + b * 65536) << "already legible: kept";
          }
        }
      }
  // The mode colours as text on the panels (the plots' legend).
  for (const Rgba mode : {palette::cruising, palette::avoiding, palette::blocking, palette::arrived})
    EXPECT_GE(contrast_ratio(legible_on(mode, palette::dark_panel, kLabelContrast), palette::dark_panel),
              kLabelContrast);
}

}  // namespace
