// The chart rasteriser: ticks, pixels where lines and cells should be, text, PNG files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <algorithm>

#include "render/chart.h"

namespace sidestep::chart {
namespace {

int dark_pixels(const Image& img) {
  int n = 0;
  for (std::size_t i = 0; i < img.rgb.size(); i += 3) n += img.rgb[i] + img.rgb[i + 1] + img.rgb[i + 2] < 300;
  return n;
}

const std::uint8_t* pixel(const Image& img, int x, int y) {
  return &img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3];
}

TEST(Chart, NiceTicksCoverTheRangeAtOneTwoFiveSteps) {
  // About 6 ticks over 1.5 wants a step of 0.25; the next 1-2-5 step is 0.5.
  const std::vector<double> t = nice_ticks(0.0, 1.5, 6);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_NEAR(t.back(), 1.5, 1e-12);
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_NEAR(t[i] - t[i - 1], 0.5, 1e-12);
  const std::vector<double> n = nice_ticks(-4.0, 8.0, 6);
  EXPECT_NEAR(n[1] - n[0], 2.0, 1e-12);
  EXPECT_NEAR(n.front(), -4.0, 1e-12);
  const std::vector<double> w = nice_ticks(0.0, 12.0, 5);  // 2.4 -> 5, never 2.5
  EXPECT_NEAR(w[1] - w[0], 5.0, 1e-12);
}

TEST(Chart, ALineCoversItsPixelsAndNothingFarAway) {
  Image img(50, 50, {255, 255, 255});
  draw_line(img, 5, 25, 45, 25, 3.0, {0, 0, 0});
  EXPECT_EQ(pixel(img, 25, 25)[0], 0);   // on the line
  EXPECT_EQ(pixel(img, 25, 35)[0], 255); // 10 px away
  EXPECT_EQ(pixel(img, 2, 25)[0], 255);  // beyond the end cap
}

TEST(Chart, TextAndPngRoundTrip) {
  std::string error;
  const Font font = Font::load(default_font_path(), error);
  ASSERT_TRUE(error.empty()) << error;
  Image img(200, 40, {255, 255, 255});
  font.draw(img, "u* = 0.5", 10, 30, 20, {0, 0, 0});
  EXPECT_GT(dark_pixels(img), 40);
  EXPECT_GT(font.text_width("wide text", 20), font.text_width("w", 20));
  const std::string path = (std::filesystem::temp_directory_path() / "sidestep-chart-test.png").string();
  ASSERT_EQ(write_png(path, img), "");
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  std::filesystem::remove(path);
}

TEST(Chart, MissingFontIsAnErrorNotACrash) {
  std::string error;
  const Font font = Font::load("/no/such/font.ttf", error);
  EXPECT_FALSE(font.ok());
  EXPECT_NE(error.find("/no/such/font.ttf"), std::string::npos);
}

TEST(Chart, HeatMapCellsTakeTheirColours) {
  std::string error;
  const Font font = Font::load(default_font_path(), error);
  HeatMap m;
  m.nx = 2, m.ny = 1, m.x0 = 0, m.x1 = 2, m.y0 = 0, m.y1 = 1;
  m.values = {0.0, std::nan("")};
  const Image img = draw_heat_map(m, font, 400, 300);
  // Plot frame is x 82..270, y 44..236: left cell low end of viridis (dark purple),
  // right cell "no data" grey.
  const std::uint8_t* left = pixel(img, 120, 140);
  const std::uint8_t* right = pixel(img, 230, 140);
  EXPECT_GT(left[2], left[1]);  // purple: more blue than green
  EXPECT_EQ(right[0], 190);
  EXPECT_EQ(right[1], 190);
}

Font test_font() {
  std::string error;
  Font font = Font::load(default_font_path(), error);
  EXPECT_TRUE(error.empty()) << error;
  return font;
}

TEST(Chart, DivergingMapGivesEachSignItsOwnEndOfTheScale) {
  // -80 % and +15 %: a scale symmetric about 0 would make +15 a pale pink; each sign
  // on its own scale makes it as red as -80 is blue, and 0 stays white.
  HeatMap m;
  m.nx = 3, m.ny = 1, m.x0 = 0, m.x1 = 3, m.y0 = 0, m.y1 = 1;
  m.values = {-80.0, 0.0, 15.0};
  m.diverging = true;
  const Image img = draw_heat_map(m, test_font(), 400, 300);
  // Frame x 82..270: cell centres at 113, 176, 239.
  const std::uint8_t *blue = pixel(img, 113, 140), *white = pixel(img, 176, 140), *red = pixel(img, 239, 140);
  EXPECT_EQ(blue[0], 33);
  EXPECT_EQ(blue[2], 172);
  EXPECT_EQ(white[0], 255);
  EXPECT_EQ(white[1], 255);
  EXPECT_EQ(red[0], 178);
  EXPECT_EQ(red[1], 24);
  // Gains only: the bar still starts at 0, white; 10 of 15 is a mid red, not the palest.
  m.values = {10.0, 15.0, 15.0};
  const Image gains = draw_heat_map(m, test_font(), 400, 300);
  const std::uint8_t* bar_bottom = pixel(gains, 270 + 22 + 9, 234);  // colour bar x 292..310, frame bottom 236
  EXPECT_GT(bar_bottom[1], 240);
  EXPECT_LT(pixel(gains, 113, 140)[1], 120);  // 10: green well below white's 255
}

// Columns and rows of pixels of one colour.
struct Extent {
  int x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1;
};
Extent extent_of(const Image& img, Rgb c, int x_max) {
  Extent e;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < x_max; ++x) {
      const std::uint8_t* p = pixel(img, x, y);
      if (p[0] == c.r && p[1] == c.g && p[2] == c.b)
        e.x0 = std::min(e.x0, x), e.x1 = std::max(e.x1, x), e.y0 = std::min(e.y0, y), e.y1 = std::max(e.y1, y);
    }
  return e;
}

TEST(Chart, OutsideLegendKeepsOneMetreEqualOnBothAxes) {
  LineChart c;
  c.equal_aspect = true;
  c.legend = Corner::outside_right;
  Series circle;
  circle.label = "a long legend label that needs room";
  circle.colour = {200, 0, 0};
  for (int k = 0; k <= 200; ++k) circle.x.push_back(std::cos(k * 0.0314159)), circle.y.push_back(std::sin(k * 0.0314159));
  c.series.push_back(circle);
  const Image img = draw_line_chart(c, test_font(), 900, 600);
  // The frame ends left of the legend box (its width: the label's + 52 px, 12 px gap).
  const int frame_right = 900 - 24 - 12 - static_cast<int>(test_font().text_width(circle.label, 13) + 52);
  int border = 255;
  for (int x = frame_right - 1; x <= frame_right + 1; ++x) border = std::min<int>(border, pixel(img, x, 300)[0]);
  EXPECT_LT(border, 150);
  EXPECT_EQ(pixel(img, 876, 300)[0], 255);  // where the frame would end with the legend inside
  const Extent e = extent_of(img, circle.colour, frame_right);
  ASSERT_GT(e.x1, e.x0);
  EXPECT_NEAR(e.x1 - e.x0, e.y1 - e.y0, 3);  // round, not stretched
}

TEST(Chart, InsetTakesTheCornerWithoutDataAndShadesItsSpan) {
  LineChart c;
  c.legend = Corner::outside_right;  // every inside corner is a candidate
  Series l;  // an L: the left edge and the bottom edge; only the top right is free
  l.x = {0, 0, 10}, l.y = {10, 0, 0};
  c.series.push_back(l);
  LineChart inset;
  inset.series.push_back(l);
  inset.x_range = Range{4, 5};
  c.insets.push_back(inset);
  const Image img = draw_line_chart(c, test_font(), 900, 600);
  // Frame 82..876 x 44..536; the inset is 0.45 x 0.5 of it, 10 px in from the top right.
  const double w = 0.45 * (876 - 82), right = 876 - 10, top = 44 + 10;
  EXPECT_LT(pixel(img, static_cast<int>(right - w / 2), static_cast<int>(top))[0], 200);  // its border
  // x = 4.5 in the main chart is shaded below the inset.
  const int x45 = static_cast<int>(82 + (4.5 + 0.5) / 11.0 * (876 - 82));  // x range -0.5..10.5, padded
  const std::uint8_t* band = pixel(img, x45, 480);
  EXPECT_EQ(band[0], 255);
  EXPECT_EQ(band[1], 236);
}

TEST(Chart, HeatMapLegendTakesTheQuietestCornerFreeOfMarks) {
  // 8 x 8 cells: the left half is uniform, the right half alternates column by
  // column; a mark sits in the top left, which the tie order would prefer.
  HeatMap m;
  m.nx = m.ny = 8, m.x0 = 0, m.x1 = 8, m.y0 = 0, m.y1 = 8;
  for (int iy = 0; iy < 8; ++iy)
    for (int ix = 0; ix < 8; ++ix) m.values.push_back(ix < 4 ? 5.0 : 9.0 * (ix % 2));
  m.marks.push_back({0.5, 7.5, "a start", {255, 255, 255}, Shape::circle, 6});
  const Image img = draw_heat_map(m, test_font(), 800, 600);
  // Frame 82..670 x 44..536. Inside the frame only the legend box is white.
  auto white = [&](int x0, int y0) {
    int n = 0;
    for (int y = y0; y < y0 + 4; ++y)
      for (int x = x0; x < x0 + 20; ++x) n += pixel(img, x, y)[0] == 255 && pixel(img, x, y)[1] == 255;
    return n;
  };
  EXPECT_EQ(white(92, 502), 80);  // bottom left, just inside the box (8 px from the frame, 28 px tall)
  EXPECT_EQ(white(92, 54), 0);    // top left: cells round the mark
  EXPECT_EQ(white(620, 54), 0);   // top right: cells
}

}  // namespace
}  // namespace sidestep::chart
