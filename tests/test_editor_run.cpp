// The editor's live run driven by scripted events under Xvfb: Space at the end keeps
// the history, an aircraft dragged in flight perturbs the run (recorded, undoable),
// the inspector reads the scrubbed moment (checked against `sidestep run --csv`) and
// moves nothing below it, parameter drags stay valid, and HiDPI scales the window.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "editor_fixture.h"

namespace {

using namespace sidestep::testing;

TEST(EditorRun, SpaceAtTheEndReplaysTheRecordingAndKeepsIt) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  EditorDir dir;
  ASSERT_EQ(dir.run(kScenarios + "/symmetric.toml",
                    "set sim.duration 3            # the run ends at the 3 s limit\n"
                    "key space\n"
                    "wait-for finished\n"
                    "expect paused\n"
                    "expect recorded 2.98 3.02\n"
                    "key space                     # at the end: replays from t = 0\n"
                    "wait 2\n"
                    "expect playing\n"
                    "expect time 0 2.5\n"
                    "expect recorded 2.98 3.02     # nothing was thrown away\n"
                    "wait-for paused\n"
                    "expect time 2.98 3.02\n"
                    "scrub 1                       # from a scrubbed moment: replays too\n"
                    "key space\n"
                    "wait 2\n"
                    "expect recorded 2.98 3.02\n"
                    "key r                         # R is the way to start over\n"
                    "expect recorded 0 1\n"),
            0)
      << dir.err();
}

// Longest spell: the filter alone blocks A1 for 11.26 s from 4.92 s (`sidestep run
// scenarios/blocking.toml --no-opinion` says the same); the button scrubs there, selects
// A1 and says so; before any run it says nobody blocked.
TEST(EditorRun, LongestSpellScrubsToTheSpellThatRunReportsAndSelectsItsAircraft) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  EditorDir dir;
  ASSERT_EQ(dir.run(kScenarios + "/blocking.toml",
                    "set opinion.enabled false\n"
                    "click item Longest spell\n"
                    "expect status no aircraft has blocked\n"
                    "expect selected none\n"
                    "click item speed\n"
                    "click item speed 32x\n"
                    "key space\n"
                    "wait-for finished 3000\n"
                    "click item Longest spell\n"
                    "expect selected 0\n"
                    "expect paused\n"
                    "expect time 4.91 4.93\n"
                    "expect status longest spell: A1, 11.26 s from 4.92 s\n"
                    "expect live 0 mode blocking\n"),
            0)
      << dir.err();
}

TEST(EditorRun, AnAircraftDraggedInFlightIsMovedTheRunRecoversAndUndoTakesItBack) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  EditorDir dir;
  const fs::path saved = dir.path / "saved.toml";
  ASSERT_EQ(dir.run(kScenarios + "/symmetric.toml",
                    "click item speed\n"
                    "click item speed 8x\n"
                    "key space\n"
                    "wait-for time 3\n"
                    "drag aircraft 0 -> world 2 -6 8   # A1, flying, into A2's way\n"
                    "expect moves 1\n"
                    "expect move 0 0 2 -6 0.06         # where it was dropped (rounded to the view)\n"
                    "expect clean                      # the file did not change\n"
                    "wait 1\n"
                    "expect moved-at 0                 # the history shows it there\n"
                    "expect playing                    # and the run went on\n"
                    "wait-for arrived 3000             # recovered: both arrive\n"
                    "expect moved-at 0\n"
                    "key ctrl+z\n"
                    "expect moves 0\n"
                    "wait 1\n"
                    "expect live 0 heading 0.785 0.05  # A1 back on its own path, towards (10, 10)\n"
                    "key ctrl+y\n"
                    "expect moves 1\n"
                    "wait 1\n"
                    "expect moved-at 0\n"
                    "save " + saved.string() + "\n"),
            0)
      << dir.err();
  EXPECT_EQ(read_text(saved).find("[[move"), std::string::npos) << "moves are not saved in the file";
}

// The CSV row of aircraft id at the step nearest t: t,id,x,y,heading,desired,nominal,safe,opinion,attention,mode.
std::vector<std::string> csv_row(const std::string& csv, double t, int id) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (cells.size() == 11 && std::abs(std::stod(cells[0]) - t) < 0.004 && std::stoi(cells[1]) == id) return cells;
  }
  return {};
}

TEST(EditorRun, TheInspectorReadsTheScrubbedMomentAsTheRunWritesItAndMovesNothing) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  EditorDir dir;
  const fs::path csv = dir.path / "trace.csv";
  ASSERT_EQ(exit_code(kBin + "/sidestep run " + kScenarios + "/symmetric.toml --quiet --csv " + csv.string()), 0);
  const std::string trace = read_text(csv);
  const std::vector<std::string> a2 = csv_row(trace, 12.1, 1), a1 = csv_row(trace, 12.1, 0);
  ASSERT_EQ(a2.size(), 11u);
  ASSERT_EQ(a1.size(), 11u);
  ASSERT_EQ(a2[10], "avoiding") << "a moment with opinions at work";
  const double distance = std::hypot(std::stod(a2[2]) - std::stod(a1[2]), std::stod(a2[3]) - std::stod(a1[3]));
  char expectations[1024];
  std::snprintf(expectations, sizeof expectations,
                "expect live 1 mode %s\n"
                "expect live 1 opinion %s 1e-4\n"
                "expect live 1 attention %s 1e-4\n"
                "expect live 1 heading %s 1e-4\n"
                "expect live 1 safe %s 1e-4\n"
                "expect live 1 x %s 1e-4\n"
                "expect live 1 y %s 1e-4\n"
                "expect live 1 nearest 0 0\n"
                "expect live 1 distance %.9g 1e-4\n",
                a2[10].c_str(), a2[8].c_str(), a2[9].c_str(), a2[4].c_str(), a2[7].c_str(), a2[2].c_str(),
                a2[3].c_str(), distance);
  ASSERT_EQ(dir.run(kScenarios + "/symmetric.toml",
                    "note-mark damping\n"
                    "note-mark timeline\n"
                    "click item list A2              # selecting fills the inspector\n"
                    "expect selected 1\n"
                    "expect mark-unmoved damping   # ... and moves nothing below it\n"
                    "expect mark-unmoved timeline\n"
                    "key escape\n"
                    "expect selected none\n"
                    "click item speed\n"
                    "click item speed 16x\n"
                    "key space\n"
                    "wait-for time 12.5\n"
                    "key space\n"
                    "scrub 12.105\n"
                    "expect time 12.09 12.11\n"
                    "click item list A2\n"
                    "expect mark-unmoved damping\n" +
                        std::string(expectations) + "screenshot " + (dir.path / "inspector.png").string() + "\n"),
            0)
      << dir.err() << expectations;
}

TEST(EditorRun, TheCursorsCoordinatesAreShownAsAClickWouldPlaceThem) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  EditorDir dir;
  ASSERT_EQ(dir.run(kScenarios + "/symmetric.toml",
                    "move world 3.01 -4.02\n"
                    "expect cursor 3 -4           # rounded to the view's step, as a click\n"
                    "move item damping\n"
                    "expect no-cursor             # over a panel: no map coordinates\n"),
            0)
      << dir.err();
}

TEST(EditorRun, DraggingAParameterPastItsRangeKeepsTheScenarioRunnable) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  EditorDir dir;
  ASSERT_EQ(dir.run(kScenarios + "/blocking.toml",
                    "drag item damping -> by -600 0 20    # far past d's lower bound\n"
                    "expect can-run\n"
                    "expect value opinion.damping 1e-300 2.999   # smaller, and still > 0\n"
                    "drag item k2 -> by -600 0 20\n"
                    "expect can-run                         # k2 > 0 still ...\n"
                    "expect value opinion.k2 0 1e-300       # ... at the bound: clamped there\n"
                    "click item Opinions                    # fold two sections: dt comes in view\n"
                    "click item Model\n"
                    "click item Simulation\n"
                    "drag item dt -> by 200 0 20            # (dt past radius / speed = 1 s: cannot run)\n"
                    "expect value sim.dt 0.011 1           # larger\n"
                    "expect can-run\n"

                    "expect value aircraft.0.start_x 10 10  # the aircraft did not move\n"),
            0)
      << dir.err();
}

// The menu bar's height in pixels: rows near the left edge in ImGui's MenuBarBg (0.14),
// within the top of the window (a border line runs above it).
int menu_bar_height(const sidestep::render::Image& img) {
  int rows = 0;
  for (int y = 0; y < std::min(img.height, 120); ++y) {
    const std::size_t k = (static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + 4) * 4;
    rows += std::abs(img.rgba[k] - 36) <= 3 && std::abs(img.rgba[k + 1] - 36) <= 3 && std::abs(img.rgba[k + 2] - 36) <= 3;
  }
  return rows;
}

TEST(EditorRun, TheWindowsContentScaleScalesTextAndWidgets) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  if (exit_code("command -v xrdb >/dev/null 2>&1") != 0) GTEST_SKIP() << "xrdb (x11-xserver-utils) is not installed";
  EditorDir dir;
  const fs::path one = dir.path / "one.png", two = dir.path / "two.png";
  ASSERT_EQ(exit_code(dir.editor(kScenarios + "/symmetric.toml --screenshot " + one.string())), 0) << dir.err();
  // Xft.dpi 192 is a 2x screen for GLFW (its content scale); -noreset keeps the setting.
  const std::string hidpi = "cd '" + dir.path.string() + "' && XDG_CONFIG_HOME='" + (dir.path / "config").string() +
                            "' xvfb-run " + dir.xvfb_options() + " -s '-screen 0 3000x2000x24 -noreset' sh -c 'echo Xft.dpi: 192 | xrdb -merge && " +
                            kBin + "/sidestep-editor " + kScenarios + "/symmetric.toml --screenshot " + two.string() +
                            "' 2>'" + (dir.path / "err.txt").string() + "'";
  ASSERT_EQ(exit_code(hidpi), 0) << dir.err();
  const sidestep::render::Image a = read_image(one), b = read_image(two);
  EXPECT_EQ(a.width, 1400);
  EXPECT_EQ(b.width, 2800) << "the window grows with the content scale";
  EXPECT_EQ(b.height, 1800);
  const int h1 = menu_bar_height(a), h2 = menu_bar_height(b);
  EXPECT_GT(h1, 15) << "a readable font: DejaVu Sans 15 px";
  EXPECT_NEAR(static_cast<double>(h2) / h1, 2.0, 0.15) << h1 << " px and " << h2 << " px";
  // --scale says the same without the X resource.
  const fs::path three = dir.path / "three.png";
  ASSERT_EQ(exit_code(dir.editor(kScenarios + "/symmetric.toml --scale 2 --size 2800x1800 --screenshot " +
                                 three.string())),
            0)
      << dir.err();
  EXPECT_EQ(menu_bar_height(read_image(three)), h2);
}

}  // namespace
