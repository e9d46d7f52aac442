// The chart rasteriser: ticks, pixels where lines and cells should be, text, PNG files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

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

}  // namespace
}  // namespace sidestep::chart
