// sidestep-editor under Xvfb: scripted edits reach the saved file, the screenshot shows
// the map and the panels, and a failed open keeps the scenario being edited.
#include <gtest/gtest.h>

#include "core/scenario_io.h"
#include "editor_fixture.h"
#include "render/palette.h"

namespace {

using namespace sidestep::testing;
using sidestep::Scenario;

TEST(Editor, ScriptedEditsAreSavedAndTheScreenshotShowsMapAndPanels) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  EditorDir dir;
  const fs::path out = dir.path / "edited.toml", png = dir.path / "edited.png";
  ASSERT_EQ(dir.run(kScenarios + "/symmetric.toml",
                    "key a                      # add an aircraft\n"
                    "click world 0 -12          # its start\n"
                    "click world 0 12           # its target\n"
                    "key escape                 # stop adding\n"
                    "expect aircraft 3\n"
                    "expect start 2 0 -12       # exactly: clicks land on round numbers\n"
                    "drag world 10 10 -> 12 8   # A1's target\n"
                    "set opinion.other_weight 2.5\n"
                    "save " + out.string() + "\n"
                    "expect clean\n"
                    "key space                  # play\n"
                    "wait 20\n"
                    "screenshot " + png.string() + "\n"),
            0)
      << dir.err();

  const sidestep::ScenarioLoad original = sidestep::load_scenario_file(kScenarios + "/symmetric.toml");
  const sidestep::ScenarioLoad saved = sidestep::load_scenario_file(out.string());
  ASSERT_TRUE(saved.ok()) << saved.error;
  const Scenario& s = saved.scenario;
  ASSERT_EQ(s.aircraft.size(), 3u);
  // Clicks are rounded to the finest 1-2-5 step of at least a pixel (0.05 m here), so
  // the file says what was meant, not -11.983240223463687.
  EXPECT_EQ(s.aircraft[2].start, (sidestep::Vec2{0.0, -12.0}));
  EXPECT_EQ(s.aircraft[2].target, (sidestep::Vec2{0.0, 12.0}));
  EXPECT_NE(read_text(out).find("start = [0.0, -12.0]"), std::string::npos) << read_text(out);
  EXPECT_NEAR(s.aircraft[0].target[0], 12.0, 0.06);
  EXPECT_NEAR(s.aircraft[0].target[1], 8.0, 0.06);
  EXPECT_EQ(s.aircraft[0].start, original.scenario.aircraft[0].start);
  EXPECT_EQ(s.aircraft[1].target, original.scenario.aircraft[1].target);
  EXPECT_EQ(s.opinion.other_weight, 2.5);
  EXPECT_EQ(s.opinion.damping, original.scenario.opinion.damping);
  EXPECT_EQ(exit_code(kBin + "/sidestep run " + out.string() + " --quiet --json " +
                      (dir.path / "summary.json").string() + " >/dev/null"),
            0);

  const sidestep::render::Image img = read_image(png);
  EXPECT_EQ(img.width, 1400);
  EXPECT_EQ(img.height, 900);
  // The dark panels (palette::dark_panel) and the renderer's paper-white map.
  const auto panel = sidestep::render::palette::dark_panel;
  EXPECT_GT(fraction_near(img, panel.r, panel.g, panel.b, 4), 0.15) << "panels";
  const auto bg = sidestep::render::palette::background;
  EXPECT_GT(fraction_near(img, bg.r, bg.g, bg.b, 3), 0.25) << "map background";
  const auto blue = sidestep::render::palette::cruising;
  EXPECT_GT(fraction_near(img, blue.r, blue.g, blue.b, 12), 0.0005) << "cruising aircraft";
}

TEST(Editor, AFailedOpenShowsTheErrorAndKeepsTheScenario) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  EditorDir dir;
  const fs::path broken = dir.write("broken.toml", "name = \"x\"\n[model]\nradius = -1.0\n");
  const fs::path kept = dir.path / "kept.toml";
  ASSERT_EQ(dir.run(kScenarios + "/symmetric.toml",
                    "set opinion.other_weight 3\n"
                    "open " + broken.string() + "\n"
                    "expect error broken.toml:3\n"
                    "expect error The current scenario is unchanged\n"
                    "key enter                  # dismiss the message\n"
                    "expect no-error\n"
                    "open " + (dir.path / "missing.toml").string() + "\n"
                    "expect error missing.toml\n"
                    "key escape\n"
                    "expect aircraft 2\n"
                    "expect dirty\n"
                    "save " + kept.string() + "\n"),
            0)
      << dir.err();
  const sidestep::ScenarioLoad load = sidestep::load_scenario_file(kept.string());
  ASSERT_TRUE(load.ok()) << load.error;
  EXPECT_EQ(load.scenario.opinion.other_weight, 3.0);
  EXPECT_EQ(load.scenario.name, "symmetric crossing");
}

TEST(Editor, UndoRedoDuplicateDeleteAndNewAsksFirst) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  EditorDir dir;
  const fs::path undone = dir.path / "undone.toml", redone = dir.path / "redone.toml";
  ASSERT_EQ(dir.run(kScenarios + "/symmetric.toml",
                    "set opinion.other_weight 3\n"
                    "drag world 10 10 -> 14 6   # one gesture, many frames\n"
                    "key ctrl+z                 # undoes the whole drag\n"
                    "save " + undone.string() + "\n"
                    "key ctrl+y\n"
                    "save " + redone.string() + "\n"
                    "click world 10 -10         # A2's start selects A2\n"
                    "key ctrl+d\n"
                    "expect aircraft 3\n"
                    "key delete                 # the copy, selected\n"
                    "expect aircraft 2\n"
                    "set opinion.other_weight 5\n"
                    "key ctrl+n                 # unsaved changes: asks\n"
                    "expect prompt\n"
                    "key escape                 # cancel: nothing lost\n"
                    "expect aircraft 2\n"
                    "expect dirty\n"),
            0)
      << dir.err();
  const sidestep::ScenarioLoad a = sidestep::load_scenario_file(undone.string());
  const sidestep::ScenarioLoad b = sidestep::load_scenario_file(redone.string());
  ASSERT_TRUE(a.ok() && b.ok()) << a.error << b.error;
  EXPECT_EQ(a.scenario.opinion.other_weight, 3.0);
  EXPECT_EQ(a.scenario.aircraft[0].target, (sidestep::Vec2{10.0, 10.0}));
  EXPECT_NEAR(b.scenario.aircraft[0].target[0], 14.0, 0.06);
  EXPECT_NEAR(b.scenario.aircraft[0].target[1], 6.0, 0.06);
}

TEST(Editor, AFailedScriptExpectationExitsOne) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  EditorDir dir;
  EXPECT_EQ(dir.run(kScenarios + "/symmetric.toml", "expect aircraft 5\n"), 1);
  EXPECT_NE(dir.err().find("test.script:1: expect aircraft 5 failed (2 aircraft)"), std::string::npos) << dir.err();
  EXPECT_EQ(dir.run(kScenarios + "/symmetric.toml", "click item No such button\n"), 1);
  EXPECT_NE(dir.err().find("no item 'No such button' on screen"), std::string::npos) << dir.err();
}

TEST(Editor, BadArgumentsAndScriptsExitTwoWithTheirLine) {
  EditorDir dir;
  const std::string editor = kBin + "/sidestep-editor ";
  EXPECT_EQ(exit_code(editor + "--help >/dev/null"), 0);
  EXPECT_EQ(exit_code(editor + "--version >/dev/null"), 0);
  EXPECT_EQ(exit_code(editor + "--bogus 2>/dev/null"), 2);
  EXPECT_EQ(exit_code(editor + "--frames 0 2>/dev/null"), 2);
  EXPECT_EQ(exit_code(editor + "--size 12 2>/dev/null"), 2);
  EXPECT_EQ(exit_code(editor + "--scale 9 2>/dev/null"), 2);
  EXPECT_EQ(exit_code(editor + "a.toml b.toml 2>/dev/null"), 2);
  const fs::path script = dir.write("bad.script", "wait 2\nclick world 1\n");
  const fs::path err = dir.path / "err.txt";
  EXPECT_EQ(exit_code(editor + "--script " + script.string() + " 2>" + err.string()), 2);
  EXPECT_NE(read_text(err).find("bad.script:2"), std::string::npos) << read_text(err);
  dir.write("bad2.script", "drag item damping by 5 5\n");
  EXPECT_EQ(exit_code(editor + "--script " + (dir.path / "bad2.script").string() + " 2>" + err.string()), 2);
  EXPECT_NE(read_text(err).find("bad2.script:1: expected '->'"), std::string::npos) << read_text(err);
}

}  // namespace
