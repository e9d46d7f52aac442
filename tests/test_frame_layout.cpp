// A frame's decorations (header, legend, opinion plot) give way to the map in small
// frames and narrow panels, and header text is cut to its room (render/renderer.h
// fit_decorations, render/font_atlas.h fit_text).
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "render/font_atlas.h"
#include "render/renderer.h"

namespace sidestep::render {
namespace {

const FontAtlas& font() {
  static const FontAtlas atlas = [] {
    std::string err;
    const std::vector<unsigned char> ttf = read_default_font(err);
    EXPECT_EQ(err, "");
    FontAtlas f = FontAtlas::bake(ttf, err);
    EXPECT_EQ(err, "");
    return f;
  }();
  return atlas;
}

TEST(FrameLayout, FramesOfTheUsualSizesKeepEveryDecoration) {
  for (const auto& [w, h] : {std::pair{1280, 720}, {1920, 1080}, {640, 360}, {800, 600}}) {
    const DrawOptions o = fit_decorations({0, 0, w, h}, DrawOptions{}, font());
    EXPECT_TRUE(o.header && o.legend && o.opinion_plot) << w << " x " << h;
  }
}

TEST(FrameLayout, ASmallFrameDropsTheLegendThenThePlotAndKeepsTheClock) {
  const DrawOptions o = fit_decorations({0, 0, 320, 180}, DrawOptions{}, font());
  EXPECT_FALSE(o.legend);
  EXPECT_FALSE(o.opinion_plot);
  EXPECT_TRUE(o.header);
  EXPECT_GE(scene_viewport({0, 0, 320, 180}, DrawOptions{}, font()).height, 180 * kLeastSceneShare / 100);
  // Too small for even the header: the map alone.
  const DrawOptions tiny = fit_decorations({0, 0, 100, 60}, DrawOptions{}, font());
  EXPECT_FALSE(tiny.header || tiny.legend || tiny.opinion_plot);
  EXPECT_EQ(scene_viewport({0, 0, 100, 60}, DrawOptions{}, font()).height, 60);
}

TEST(FrameLayout, TheMapKeepsItsShareAtEverySizeAndNothingReturnsUnasked) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> width(60, 2000), height(60, 1200);
  std::bernoulli_distribution coin(0.5);
  for (int k = 0; k < 2000; ++k) {
    const Viewport vp{coin(rng) ? 0 : 37, coin(rng) ? 0 : 11, width(rng), height(rng)};
    DrawOptions asked;
    asked.header = coin(rng), asked.legend = coin(rng), asked.opinion_plot = coin(rng);
    asked.selected = coin(rng) ? 0 : -1;  // the arcs' legend rows
    const DrawOptions o = fit_decorations(vp, asked, font());
    EXPECT_TRUE(!o.header || asked.header);
    EXPECT_TRUE(!o.legend || asked.legend);
    EXPECT_TRUE(!o.opinion_plot || asked.opinion_plot);
    const Viewport scene = scene_viewport(vp, asked, font());
    EXPECT_GE(scene.height * 100, vp.height * kLeastSceneShare) << vp.width << " x " << vp.height;
    EXPECT_GE(scene.y, vp.y);
    EXPECT_LE(scene.y + scene.height, vp.y + vp.height);
    // What fits stays put when fitted again, and a decoration goes only when it must:
    // give back the last one dropped and the fit takes something away again.
    const auto same = [](const DrawOptions& a, const DrawOptions& b) {
      return a.header == b.header && a.legend == b.legend && a.opinion_plot == b.opinion_plot;
    };
    EXPECT_TRUE(same(fit_decorations(vp, o, font()), o));
    DrawOptions back = o;
    if (asked.header && !o.header) back.header = true;
    else if (asked.opinion_plot && !o.opinion_plot) back.opinion_plot = true;
    else if (asked.legend && !o.legend) back.legend = true;
    else continue;
    EXPECT_FALSE(same(fit_decorations(vp, back, font()), back)) << vp.width << " x " << vp.height;
  }
}

TEST(FrameLayout, TextThatFitsIsKept) {
  EXPECT_EQ(fit_text(font(), "with opinions", 18, 1000.0f), "with opinions");
  const float exact = text_width(font(), "with opinions", 18);
  EXPECT_EQ(fit_text(font(), "with opinions", 18, exact), "with opinions");
}

TEST(FrameLayout, LongTextIsCutToWholeCodePointsWithAnEllipsis) {
  const std::string note = "arrived 32 of 32 \u00b7 flight time mean 115.1 s \u00b7 \u03b8* \u0394";
  for (float room = 0.0f; room < text_width(font(), note, 14); room += 3.0f) {
    const std::string cut = fit_text(font(), note, 14, room);
    EXPECT_LE(text_width(font(), cut, 14), room) << room;
    if (cut.empty()) {
      EXPECT_LT(room, text_width(font(), "\u2026", 14));
      continue;
    }
    ASSERT_GE(cut.size(), 3u);
    EXPECT_EQ(cut.substr(cut.size() - 3), "\u2026");
    const std::string prefix = cut.substr(0, cut.size() - 3);
    EXPECT_EQ(note.compare(0, prefix.size(), prefix), 0) << "a prefix of the text";
    // Whole code points: the prefix decodes without a replacement character.
    for (std::size_t i = 0; i < prefix.size();) EXPECT_NE(next_code_point(prefix, i), U'\ufffd');
    // The longest such prefix: one more code point would not fit.
    std::size_t next = prefix.size();
    next_code_point(note, next);
    EXPECT_GT(text_width(font(), note.substr(0, next) + "\u2026", 14), room);
  }
}

}  // namespace
}  // namespace sidestep::render
