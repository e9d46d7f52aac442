// The renderer offscreen: aircraft appear where the camera puts them, in their mode's
// colour, and a small frame matches a stored golden image.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "core/recording.h"
#include "core/scenario_io.h"
#include "offscreen_renderer.h"
#include "render/palette.h"

namespace sidestep {
namespace {

using testing::colour_distance;
using testing::pixel;

Scenario blocking(bool opinion) {
  const ScenarioLoad load = load_scenario_file(SIDESTEP_SCENARIOS "/blocking.toml");
  EXPECT_TRUE(load.ok()) << load.error;
  Scenario s = load.scenario;
  s.opinion.enabled = opinion;
  return s;
}

// The first frame in which aircraft i is in mode m, or frames() if none.
std::size_t first_frame_in(const Recording& rec, std::size_t i, Mode m) {
  for (std::size_t f = 0; f < rec.frames(); ++f)
    if (rec.mode[rec.at(f, i)] == m) return f;
  return rec.frames();
}

// Draw frame f and check every aircraft's glyph: the pixel just ahead of its position
// (inside the dart) has the colour of its mode.
void expect_glyph_colours(testing::OffscreenRenderer& o, const Scenario& s, const Recording& rec,
                          std::size_t f, int kW = 640, int kH = 480) {
  render::FrameInput in;
  in.scenario = &s;
  in.run = &rec;
  in.time = rec.time[f];
  in.options.labels = false;  // nothing drawn over the glyphs' surroundings
  const render::Viewport vp{0, 0, kW, kH};
  const render::Viewport scene = o.renderer->scene_viewport(vp, in.options);
  const render::Camera cam = render::fit_run(s, &rec, scene);
  o.renderer->begin_frame(kW, kH);
  o.renderer->draw(in, vp, cam);
  const render::Image img = o.read();
  for (std::size_t i = 0; i < rec.aircraft; ++i) {
    const std::size_t a = rec.at(f, i);
    const double h = rec.heading[a];
    const double ahead = 2.0 / cam.pixels_per_metre;  // 2 px towards the nose
    const render::Point p = render::to_pixel(cam, scene, rec.x[a] + ahead * std::cos(h),
                                             rec.y[a] + ahead * std::sin(h));
    const int x = static_cast<int>(p.x), y = static_cast<int>(p.y);
    ASSERT_TRUE(x >= 0 && y >= 0 && x < kW && y < kH);
    const render::Rgba want = render::mode_colour(rec.mode[a]);
    EXPECT_LE(colour_distance(pixel(img, x, y), want), 24)
        << "aircraft " << i << " at frame " << f << " (t = " << rec.time[f] << " s), mode "
        << mode_name(rec.mode[a]) << ", pixel (" << x << ", " << y << ")";
  }
  // A corner of the scene far from everything is background or grid.
  const render::Rgba corner = pixel(img, scene.x + 3, scene.y + 3);
  EXPECT_TRUE(colour_distance(corner, render::palette::background) <= 6 ||
              colour_distance(corner, render::palette::grid) <= 6);
}

// Cruising at the start, blocking later (the filter alone blocks here), grey once arrived,
// drawn by o, opened at width x height.
void expect_filter_run_colours(testing::OffscreenRenderer& o, int width, int height) {
  const Scenario s = blocking(false);
  const RecordedRun run = record_run(s, 0.1);
  const Recording& rec = run.recording;
  expect_glyph_colours(o, s, rec, 0, width, height);
  const std::size_t blocked = first_frame_in(rec, 0, Mode::blocking);
  ASSERT_LT(blocked, rec.frames()) << "the filter-only run never blocks";
  expect_glyph_colours(o, s, rec, blocked + 5, width, height);
  expect_glyph_colours(o, s, rec, rec.frames() - 1, width, height);
}

TEST(RenderFrame, AircraftHaveTheirModeColourWhereTheyProject) {
  testing::OffscreenRenderer o;
  ASSERT_EQ(o.open(640, 480), "");
  expect_filter_run_colours(o, 640, 480);
}

TEST(RenderFrame, AvoidingAircraftAreOrange) {
  testing::OffscreenRenderer o;
  ASSERT_EQ(o.open(640, 480), "");
  const Scenario s = blocking(true);
  const RecordedRun run = record_run(s, 0.1);
  const std::size_t f = first_frame_in(run.recording, 0, Mode::avoiding);
  ASSERT_LT(f, run.recording.frames());
  expect_glyph_colours(o, s, run.recording, f + 1);
}

// A thumbnail drops the legend and the opinion plot (render/renderer.h fit_decorations),
// and draws the map where scene_viewport says it is.
TEST(RenderFrame, AThumbnailDrawsItsMapWhereTheLayoutPutsIt) {
  testing::OffscreenRenderer o;
  ASSERT_EQ(o.open(320, 180), "");
  const render::Viewport scene = o.renderer->scene_viewport({0, 0, 320, 180}, render::DrawOptions{});
  EXPECT_GE(scene.height, 180 * render::kLeastSceneShare / 100);
  expect_filter_run_colours(o, 320, 180);
}

constexpr int kGoldenW = 400, kGoldenH = 300;
constexpr const char* kGolden = SIDESTEP_GOLDEN "/blocking_t6_400x300.png";

// A small supersampled frame of the opinion run at time t, filter arcs of A1 shown.
render::Image small_frame(double t) {
  testing::OffscreenRenderer o;
  EXPECT_EQ(o.open(kGoldenW, kGoldenH, 2), "");
  if (!o.renderer) return {};
  const Scenario s = blocking(true);
  const RecordedRun run = record_run(s, 0.1);
  render::FrameInput in;
  in.scenario = &s;
  in.run = &run.recording;
  in.time = t;
  in.label = "golden";
  in.options.legend = false;
  in.options.selected = 0;
  const render::Viewport vp{0, 0, kGoldenW, kGoldenH};
  o.renderer->begin_frame(kGoldenW, kGoldenH, o.target->scale());
  o.renderer->draw(in, vp, render::fit_run(s, &run.recording, o.renderer->scene_viewport(vp, in.options)));
  return o.read();
}

// Pixels whose colours differ by more than 60 (of 765).
int pixels_far_off(const render::Image& a, const render::Image& b, double* mean = nullptr) {
  double total = 0.0;
  int far_off = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const int d = colour_distance(pixel(a, x, y), pixel(b, x, y));
      total += d;
      far_off += d > 60;
    }
  if (mean) *mean = total / (a.width * a.height * 3.0);
  return far_off;
}

render::Image golden() {
  render::Image g;
  std::string err;
  EXPECT_TRUE(render::read_png(kGolden, g, err)) << err;
  EXPECT_EQ(g.width, kGoldenW);
  EXPECT_EQ(g.height, kGoldenH);
  return g;
}

// The frame at t = 6 s against tests/golden/. Allowed: a small mean difference and a
// few pixels far off (rasteriser changes on edges). SIDESTEP_UPDATE_GOLDEN=1 rewrites it.
TEST(RenderFrame, MatchesTheGoldenImage) {
  const render::Image img = small_frame(6.0);
  ASSERT_EQ(img.width, kGoldenW);
  if (const char* update = std::getenv("SIDESTEP_UPDATE_GOLDEN"); update && *update == '1') {
    const auto bytes = render::encode_png(img);
    std::ofstream(kGolden, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
  const render::Image g = golden();
  ASSERT_EQ(g.width, kGoldenW);
  double mean = 0.0;
  EXPECT_LT(pixels_far_off(img, g, &mean), kGoldenW * kGoldenH / 200);
  EXPECT_LT(mean, 1.5) << "mean difference per channel";
}

// The comparison can fail: another moment differs clearly from the golden image.
TEST(RenderFrame, ADifferentMomentDiffersFromTheGoldenImage) {
  const render::Image img = small_frame(12.0);
  const render::Image g = golden();
  ASSERT_EQ(img.width, g.width);
  EXPECT_GT(pixels_far_off(img, g), kGoldenW * kGoldenH / 200);
}

}  // namespace
}  // namespace sidestep
