// sidestep-editor under Xvfb: scripted edits reach the saved file, the screenshot shows
// the map and the panels, and a failed open keeps the scenario being edited.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

#include "core/scenario_io.h"
#include "render/image_io.h"
#include "render/palette.h"

namespace {

namespace fs = std::filesystem;
using sidestep::Scenario;

const std::string kBin = SIDESTEP_BIN;
const std::string kScenarios = SIDESTEP_SCENARIOS;

int exit_code(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool have_xvfb() { return exit_code("command -v xvfb-run >/dev/null 2>&1") == 0; }

std::string under_xvfb(const std::string& args) {
  return "xvfb-run -a -s '-screen 0 1600x1000x24' " + kBin + "/sidestep-editor " + args;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("sidestep-editor-test-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name) << text;
    return path / name;
  }
};

// Fraction of pixels within tol (per channel) of the colour.
double fraction_near(const sidestep::render::Image& img, int r, int g, int b, int tol) {
  std::size_t hits = 0;
  for (std::size_t k = 0; k + 3 < img.rgba.size(); k += 4)
    if (std::abs(img.rgba[k] - r) <= tol && std::abs(img.rgba[k + 1] - g) <= tol &&
        std::abs(img.rgba[k + 2] - b) <= tol)
      ++hits;
  return static_cast<double>(hits) / static_cast<double>(img.rgba.size() / 4);
}

TEST(Editor, ScriptedEditsAreSavedAndTheScreenshotShowsMapAndPanels) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  TempDir dir;
  const fs::path out = dir.path / "edited.toml", png = dir.path / "edited.png";
  const fs::path script = dir.write("edit.script",
                                    "key a                      # add an aircraft\n"
                                    "click world 0 -12          # its start\n"
                                    "click world 0 12           # its target\n"
                                    "key escape                 # stop adding\n"
                                    "expect aircraft 3\n"
                                    "drag world 10 10 -> 12 8   # A1's target\n"
                                    "set opinion.other_weight 2.5\n"
                                    "save " + out.string() + "\n"
                                    "expect clean\n"
                                    "key space                  # play\n"
                                    "wait 20\n"
                                    "screenshot " + png.string() + "\n");
  ASSERT_EQ(exit_code(under_xvfb(kScenarios + "/symmetric.toml --script " + script.string())), 0);

  const sidestep::ScenarioLoad original = sidestep::load_scenario_file(kScenarios + "/symmetric.toml");
  const sidestep::ScenarioLoad saved = sidestep::load_scenario_file(out.string());
  ASSERT_TRUE(saved.ok()) << saved.error;
  const Scenario& s = saved.scenario;
  ASSERT_EQ(s.aircraft.size(), 3u);
  // The map is 22 px per metre or so: a click lands within a pixel of its point.
  EXPECT_NEAR(s.aircraft[2].start[0], 0.0, 0.1);
  EXPECT_NEAR(s.aircraft[2].start[1], -12.0, 0.1);
  EXPECT_NEAR(s.aircraft[2].target[1], 12.0, 0.1);
  EXPECT_NEAR(s.aircraft[0].target[0], 12.0, 0.1);
  EXPECT_NEAR(s.aircraft[0].target[1], 8.0, 0.1);
  EXPECT_EQ(s.aircraft[0].start, original.scenario.aircraft[0].start);
  EXPECT_EQ(s.aircraft[1].target, original.scenario.aircraft[1].target);
  EXPECT_EQ(s.opinion.other_weight, 2.5);
  EXPECT_EQ(s.opinion.damping, original.scenario.opinion.damping);
  EXPECT_EQ(exit_code(kBin + "/sidestep run " + out.string() + " --json " +
                      (dir.path / "summary.json").string() + " >/dev/null"),
            0);

  sidestep::render::Image img;
  std::string error;
  ASSERT_TRUE(sidestep::render::read_png(png.string(), img, error)) << error;
  EXPECT_EQ(img.width, 1400);
  EXPECT_EQ(img.height, 900);
  // ImGui's dark panels (WindowBg 0.06) and the renderer's paper-white map.
  EXPECT_GT(fraction_near(img, 15, 15, 15, 4), 0.15) << "panels";
  const auto bg = sidestep::render::palette::background;
  EXPECT_GT(fraction_near(img, bg.r, bg.g, bg.b, 3), 0.25) << "map background";
  const auto blue = sidestep::render::palette::cruising;
  EXPECT_GT(fraction_near(img, blue.r, blue.g, blue.b, 12), 0.0005) << "cruising aircraft";
}

TEST(Editor, AFailedOpenShowsTheErrorAndKeepsTheScenario) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  TempDir dir;
  const fs::path broken = dir.write("broken.toml", "name = \"x\"\n[model]\nradius = -1.0\n");
  const fs::path kept = dir.path / "kept.toml";
  const fs::path script = dir.write("fail.script",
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
                                    "save " + kept.string() + "\n");
  ASSERT_EQ(exit_code(under_xvfb(kScenarios + "/symmetric.toml --script " + script.string())), 0);
  const sidestep::ScenarioLoad load = sidestep::load_scenario_file(kept.string());
  ASSERT_TRUE(load.ok()) << load.error;
  EXPECT_EQ(load.scenario.opinion.other_weight, 3.0);
  EXPECT_EQ(load.scenario.name, "symmetric crossing");
}

TEST(Editor, UndoRedoDuplicateDeleteAndNewAsksFirst) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  TempDir dir;
  const fs::path undone = dir.path / "undone.toml", redone = dir.path / "redone.toml";
  const fs::path script = dir.write("undo.script",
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
                                    "expect dirty\n");
  ASSERT_EQ(exit_code(under_xvfb(kScenarios + "/symmetric.toml --script " + script.string())), 0);
  const sidestep::ScenarioLoad a = sidestep::load_scenario_file(undone.string());
  const sidestep::ScenarioLoad b = sidestep::load_scenario_file(redone.string());
  ASSERT_TRUE(a.ok() && b.ok()) << a.error << b.error;
  EXPECT_EQ(a.scenario.opinion.other_weight, 3.0);
  EXPECT_EQ(a.scenario.aircraft[0].target, (sidestep::Vec2{10.0, 10.0}));
  EXPECT_NEAR(b.scenario.aircraft[0].target[0], 14.0, 0.1);
  EXPECT_NEAR(b.scenario.aircraft[0].target[1], 6.0, 0.1);
}

TEST(Editor, AFailedScriptExpectationExitsOne) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  TempDir dir;
  const fs::path script = dir.write("wrong.script", "expect aircraft 5\n");
  EXPECT_EQ(exit_code(under_xvfb(kScenarios + "/symmetric.toml --script " + script.string() +
                                 " 2>/dev/null")),
            1);
}

TEST(Editor, BadArgumentsAndScriptsExitTwoWithTheirLine) {
  TempDir dir;
  const std::string editor = kBin + "/sidestep-editor ";
  EXPECT_EQ(exit_code(editor + "--help >/dev/null"), 0);
  EXPECT_EQ(exit_code(editor + "--version >/dev/null"), 0);
  EXPECT_EQ(exit_code(editor + "--bogus 2>/dev/null"), 2);
  EXPECT_EQ(exit_code(editor + "--frames 0 2>/dev/null"), 2);
  EXPECT_EQ(exit_code(editor + "--size 12 2>/dev/null"), 2);
  EXPECT_EQ(exit_code(editor + "a.toml b.toml 2>/dev/null"), 2);
  const fs::path script = dir.write("bad.script", "wait 2\nclick world 1\n");
  const fs::path err = dir.path / "err.txt";
  EXPECT_EQ(exit_code(editor + "--script " + script.string() + " 2>" + err.string()), 2);
  EXPECT_NE(read_text(err).find("bad.script:2"), std::string::npos) << read_text(err);
}

}  // namespace
