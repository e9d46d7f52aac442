// The editor's menus and dialogs driven by scripted clicks and keys under Xvfb: the
// file browser (clicks, folders, recent files, Enter), Esc, a refused save, a missing
// file, files dropped on the window, video export with its progress, screenshots.
#include <gtest/gtest.h>

#include "core/scenario_io.h"
#include "editor_fixture.h"
#include "render/palette.h"

namespace {

using namespace sidestep::testing;

TEST(EditorDialogs, OpenDialogClicksFoldersRecentFilesAndEnter) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  EditorDir dir;
  const std::string top = (dir.path / "work").string(), sub = (dir.path / "work" / "sub").string();
  dir.write("work/blocking.toml", read_text(kScenarios + "/blocking.toml"));
  dir.write("work/sub/symmetric.toml", read_text(kScenarios + "/symmetric.toml"));
  dir.write("work/sub/notes.txt", "not a scenario\n");
  ASSERT_EQ(dir.run(top + "/blocking.toml",
                    "key ctrl+o\n"
                    "expect dialog open\n"
                    "expect folder " + top + "       # beside the current file\n"
                    "click item sub/                 # a folder: go in\n"
                    "expect folder " + sub + "\n"
                    "click item symmetric.toml       # a file: picked, shown in the field\n"
                    "expect field symmetric.toml\n"
                    "expect dialog open\n"
                    "key enter                       # a tap: opens what the field says\n"
                    "expect dialog none\n"
                    "expect path sub/symmetric.toml\n"
                    "expect aircraft 2\n"
                    "key ctrl+o\n"
                    "expect folder " + sub + "\n"
                    "click item ..                   # up\n"
                    "expect folder " + top + "\n"
                    "double-click item blocking.toml # opens at once\n"
                    "expect dialog none\n"
                    "expect path work/blocking.toml\n"
                    "expect recent sub/symmetric.toml\n"
                    "key ctrl+o\n"
                    "double-click item recent symmetric.toml\n"
                    "expect path sub/symmetric.toml\n"
                    "key ctrl+o\n"
                    "type " + top + "                # a folder typed and Enter: go there\n"
                    "key enter\n"
                    "expect folder " + top + "\n"
                    "expect dialog open\n"
                    "key escape\n"
                    "expect dialog none\n"
                    "expect path sub/symmetric.toml\n"),
            0)
      << dir.err();
  // The recent files outlive the session, newest first.
  const std::string recent = read_text(dir.path / "config" / "sidestep" / "recent-files");
  EXPECT_EQ(recent.substr(0, recent.find('\n')), sub + "/symmetric.toml") << recent;
  EXPECT_NE(recent.find(top + "/blocking.toml\n"), std::string::npos) << recent;
}

TEST(EditorDialogs, EscClosesTheMenuAndTheHelpAndShortcutsWorkAfter) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  EditorDir dir;
  ASSERT_EQ(dir.run(kScenarios + "/symmetric.toml",
                    "click item File\n"
                    "expect menu\n"
                    "key escape\n"
                    "expect no-menu\n"
                    "key f1\n"
                    "expect help\n"
                    "key escape\n"
                    "expect no-help\n"
                    "click world 10 -10          # select A2: Esc is still for the map\n"
                    "expect selected 1\n"
                    "key escape\n"
                    "expect selected none\n"
                    "set opinion.other_weight 5\n"
                    "key ctrl+n                  # unsaved: asks\n"
                    "expect prompt\n"
                    "key escape\n"
                    "expect no-prompt\n"
                    "click item Edit\n"
                    "expect menu\n"
                    "key ctrl+n                  # with a menu open: closes it and asks\n"
                    "expect no-menu\n"
                    "expect prompt\n"
                    "click item Discard changes\n"
                    "expect aircraft 0\n"
                    "expect clean\n"),
            0)
      << dir.err();
}

TEST(EditorDialogs, ARefusedSaveSaysNotSavedAndNeverSaved) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  EditorDir dir;
  const fs::path file = dir.write("mine.toml", read_text(kScenarios + "/symmetric.toml"));
  ASSERT_EQ(dir.run(file.string(),
                    "key ctrl+s\n"
                    "expect status saved " + file.string() + "\n"
                    "drag world 10 -10 -> -10 -9.5   # A2's start onto A1's: cannot run\n"
                    "expect no-status              # 'saved' is stale once edited\n"
                    "key ctrl+s\n"
                    "expect error not saved\n"
                    "key enter\n"
                    "expect status not saved: " + file.string() + "\n"
                    "expect dirty\n"),
            0)
      << dir.err();
  // The file is the first save's: A2 still starts at (10, -10).
  const sidestep::ScenarioLoad load = sidestep::load_scenario_file(file.string());
  ASSERT_TRUE(load.ok()) << load.error;
  EXPECT_EQ(load.scenario.aircraft[1].start, (sidestep::Vec2{10.0, -10.0}));
}

TEST(EditorDialogs, AMissingFileSaysSoAndSaveCreatesIt) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  EditorDir dir;
  const fs::path file = dir.path / "symetric.toml";  // a typo
  ASSERT_EQ(dir.run(file.string(),
                    "expect title File not found\n"
                    "expect error symetric.toml does not exist\n"
                    "key enter\n"
                    "expect no-error\n"
                    "expect aircraft 0\n"
                    "key a\n"
                    "click world -5 0\n"
                    "click world 5 0\n"
                    "click world 0 -5\n"
                    "click world 0 5\n"
                    "key escape\n"
                    "key ctrl+s\n"
                    "expect clean\n"),
            0)
      << dir.err();
  const sidestep::ScenarioLoad load = sidestep::load_scenario_file(file.string());
  ASSERT_TRUE(load.ok()) << load.error;
  EXPECT_EQ(load.scenario.aircraft.size(), 2u);
}

TEST(EditorDialogs, DroppedScenarioFilesOpenAndAskFirst) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  EditorDir dir;
  const fs::path notes = dir.write("notes.txt", "hello\n");
  ASSERT_EQ(dir.run(kScenarios + "/symmetric.toml",
                    "drop " + notes.string() + "\n"
                    "expect error not a scenario\n"
                    "key enter\n"
                    "drop " + notes.string() + " " + kScenarios + "/blocking.toml\n"
                    "expect path blocking.toml\n"
                    "set opinion.other_weight 5\n"
                    "drop " + kScenarios + "/symmetric.toml\n"
                    "expect prompt                # unsaved edits: ask first\n"
                    "expect path blocking.toml\n"
                    "click item Discard changes\n"
                    "expect path symmetric.toml\n"
                    "expect clean\n"),
            0)
      << dir.err();
}

TEST(EditorDialogs, ExportGoesToTheCurrentFolderWithProgressAndEta) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  EditorDir dir;
  const fs::path shot = dir.path / "exporting.png";
  ASSERT_EQ(dir.run(kScenarios + "/symmetric.toml",
                    "set sim.duration 1\n"
                    "key ctrl+e\n"
                    "expect dialog export\n"
                    "expect folder " + dir.path.string() + "   # the current folder, not scenarios/\n"
                    "expect field symmetric.mp4\n"
                    "click item video size\n"
                    "click item size 640x360\n"
                    "click item file name\n"
                    "key ctrl+a\n"
                    "type frames                 # a folder of PNG frames (no ffmpeg needed)\n"
                    "expect field frames\n"
                    "key enter\n"
                    "expect dialog none\n"
                    "wait-for exporting 100\n"
                    "wait-for progress 3 3000\n"
                    "screenshot " + shot.string() + "\n"
                    "wait-for export-done 6000\n"
                    "expect status exported " + (dir.path / "frames").string() + "\n"),
            0)
      << dir.err();
  // 1 s of run plus the 1 s hold, at 30 frames per second, 640 x 360.
  std::size_t frames = 0;
  for (const auto& f : fs::directory_iterator(dir.path / "frames")) frames += f.path().extension() == ".png";
  EXPECT_EQ(frames, 60u);
  EXPECT_EQ(read_image(dir.path / "frames" / "frame_00000.png").width, 640);
  // The progress bar (ImGui's PlotHistogram yellow) is in the menu bar of the screenshot.
  const sidestep::render::Image img = read_image(shot);
  std::size_t yellow = 0;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::size_t k = (static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) * 4;
      yellow += std::abs(img.rgba[k] - 230) < 12 && std::abs(img.rgba[k + 1] - 179) < 12 && img.rgba[k + 2] < 20;
    }
  EXPECT_GT(yellow, 20u) << "no progress bar in the menu bar";
}

TEST(EditorDialogs, SaveScreenshotWritesTheWindowWithoutTheDialog) {
  if (!have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  EditorDir dir;
  const fs::path shot = dir.path / "symmetric-screenshot.png";
  ASSERT_EQ(dir.run(kScenarios + "/symmetric.toml",
                    "click item File\n"
                    "click item File>Save screenshot...\n"
                    "expect dialog screenshot\n"
                    "expect folder " + dir.path.string() + "\n"
                    "expect field symmetric-screenshot.png\n"
                    "key enter\n"
                    "wait-for file " + shot.string() + " 20\n"
                    "expect status saved a screenshot\n"
                    "key f12                     # again: the file exists, so it asks\n"
                    "key enter\n"
                    "expect dialog screenshot\n"
                    "key enter\n"
                    "expect dialog none\n",
                    "--size 900x600"),
            0)
      << dir.err();
  const sidestep::render::Image img = read_image(shot);
  EXPECT_EQ(img.width, 900);
  EXPECT_EQ(img.height, 600);
  // No modal dimming in the picture: the map keeps its paper white.
  const auto bg = sidestep::render::palette::background;
  EXPECT_GT(fraction_near(img, bg.r, bg.g, bg.b, 3), 0.2);
}

}  // namespace
