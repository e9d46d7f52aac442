// sidestep render from the outside: the demo video checked with ffprobe, and bad
// input that exits 2 with a message and leaves no file.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "render/image_io.h"

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr
};

Result shell(const std::string& command) {
  Result r;
  std::FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) r.output += buf;
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

const std::string kSidestep = SIDESTEP_BIN "/sidestep";
const std::string kBlocking = SIDESTEP_SCENARIOS "/blocking.toml";

fs::path scratch_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sidestep_render_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

bool empty_dir(const fs::path& d) { return fs::is_empty(d); }

// The demo: blocking.toml with --compare as H.264; its frame count is the runs'
// length plus the 1 s hold, times the frame rate.
TEST(RenderCli, CompareVideoOfTheBlockingEncounterIsH264WithEveryFrame) {
  if (shell("command -v ffprobe").code != 0) GTEST_SKIP() << "no ffprobe";
  const fs::path dir = scratch_dir("video");
  const fs::path video = dir / "blocking.mp4";
  const Result r = shell(kSidestep + " render " + kBlocking + " --compare --width 640 --height 360 --out " +
                         video.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find(video.string()), std::string::npos) << "says where it wrote";

  const Result summary = shell(kSidestep + " run " + kBlocking + " --compare --json - --quiet");
  ASSERT_EQ(summary.code, 0) << summary.output;
  const auto j = nlohmann::json::parse(summary.output);
  const double end = std::max(j["filter_only"]["time"].get<double>(), j["with_opinion"]["time"].get<double>());
  const long expected = std::lround((end + 1.0) * 30.0);

  const Result probe = shell("ffprobe -v error -select_streams v:0 -count_frames -show_entries "
                             "stream=codec_name,pix_fmt,width,height,nb_read_frames,r_frame_rate,duration "
                             "-of json " + video.string());
  ASSERT_EQ(probe.code, 0) << probe.output;
  const auto s = nlohmann::json::parse(probe.output)["streams"][0];
  EXPECT_EQ(s["codec_name"], "h264");
  EXPECT_EQ(s["pix_fmt"], "yuv420p");
  EXPECT_EQ(s["width"], 640);
  EXPECT_EQ(s["height"], 360);
  EXPECT_EQ(s["r_frame_rate"], "30/1");
  const long frames = std::stol(s["nb_read_frames"].get<std::string>());
  const double duration = std::stod(s["duration"].get<std::string>());
  EXPECT_EQ(frames, std::lround(duration * 30.0)) << "frame count = duration x fps";
  EXPECT_EQ(frames, expected) << "(run length " << end << " s + 1 s hold) x 30 fps";
  fs::remove_all(dir);
}

TEST(RenderCli, PngFrameAndFigureAreWritten) {
  const fs::path dir = scratch_dir("png");
  Result r = shell(kSidestep + " render " + kBlocking + " --time 6 --width 320 --height 200 --out " +
                   (dir / "f.png").string());
  EXPECT_EQ(r.code, 0) << r.output;
  r = shell(kSidestep + " render " + kBlocking + " --figure --compare --width 400 --height 300 --out " +
            (dir / "fig.png").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_GT(fs::file_size(dir / "f.png"), 1000u);
  EXPECT_GT(fs::file_size(dir / "fig.png"), 1000u);
  fs::remove_all(dir);
}

// --zoom: the frame shows a few metres around the selected aircraft, so the world runs
// past the scene's edges; the band above the header stays the background (the world is
// masked there), and the picture differs from the whole run's.
TEST(RenderCli, ZoomFollowsTheSelectedAircraftAndKeepsTheWorldInTheScene) {
  const fs::path dir = scratch_dir("zoom");
  const std::string common = kSidestep + " render " + kBlocking + " --time 6 --width 320 --height 200 --out ";
  Result r = shell(common + (dir / "zoom.png").string() + " --zoom 1");
  ASSERT_EQ(r.code, 0) << r.output;
  r = shell(common + (dir / "whole.png").string());
  ASSERT_EQ(r.code, 0) << r.output;
  sidestep::render::Image zoom, whole;
  std::string err;
  ASSERT_TRUE(sidestep::render::read_png((dir / "zoom.png").string(), zoom, err)) << err;
  ASSERT_TRUE(sidestep::render::read_png((dir / "whole.png").string(), whole, err)) << err;
  ASSERT_EQ(zoom.rgba.size(), whole.rgba.size());
  EXPECT_NE(zoom.rgba, whole.rgba);
  int foreign = 0;  // pixels of the top rows that are not the background
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < zoom.width; ++x) {
      const std::uint8_t* p = &zoom.rgba[static_cast<std::size_t>(4 * (y * zoom.width + x))];
      foreign += p[0] != 250 || p[1] != 250 || p[2] != 247;
    }
  EXPECT_EQ(foreign, 0);
  fs::remove_all(dir);
}

TEST(RenderCli, FolderGetsNumberedFrames) {
  const fs::path dir = scratch_dir("frames");
  const Result r = shell(kSidestep + " render " + kBlocking + " --width 160 --height 100 --fps 2 --speed 10 --out " +
                         (dir / "frames").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_00000.png"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_00003.png"));
  fs::remove_all(dir);
}

struct BadCase {
  const char* args;
  const char* message;  // part of the error
};

// How gtest (and so ctest's test names) shows a case.
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.args; }

class RenderBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(RenderBadInput, ExitsTwoWithAMessageAndLeavesNoFile) {
  const fs::path dir = scratch_dir("bad");
  std::string args = GetParam().args;
  for (std::size_t k; (k = args.find("DIR")) != std::string::npos;) args.replace(k, 3, dir.string());
  const Result r = shell(kSidestep + " render " + kBlocking + " " + args);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().message), std::string::npos) << r.output;
  EXPECT_TRUE(empty_dir(dir)) << "left a file behind";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RenderBadInput,
    ::testing::Values(BadCase{"--out DIR/missing/x.mp4", "cannot write"},
                      BadCase{"--out DIR/missing/x.png", "cannot write"},
                      BadCase{"--out DIR/x.avi", "unknown extension"},
                      BadCase{"--out DIR/x.png --width 0", "--width"},
                      BadCase{"--out DIR/x.mp4 --height 0", "--height"},
                      BadCase{"--out DIR/x.mp4 --width 641", "even"},
                      BadCase{"--out DIR/x.mp4 --fps 0", "--fps"},
                      BadCase{"--out DIR/x.png --set model.radius=-1", "radius"},
                      BadCase{"--out DIR/x.mp4 --figure", "--figure"},
                      BadCase{"--out DIR/x.png --zoom 0", "--zoom"},
                      BadCase{"--out DIR/x.png --zoom 2 --figure", "--figure"},
                      BadCase{"--out DIR/x.png --zoom 2 --select -1", "--select"},
                      BadCase{"--width 100", "--out"}),
    // Named after the expected message, so ctest lists what each case checks.
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string name = std::to_string(info.index) + "_";
      for (char ch : std::string(info.param.message))
        name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return name;
    });

TEST(RenderCli, MissingFfmpegIsAClearError) {
  const fs::path dir = scratch_dir("noffmpeg");
  const Result r = shell("env -u SIDESTEP_FFMPEG PATH=/nonexistent " + kSidestep + " render " + kBlocking +
                         " --out " + (dir / "x.mp4").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("ffmpeg"), std::string::npos) << r.output;
  EXPECT_TRUE(empty_dir(dir));
  fs::remove_all(dir);
}

}  // namespace
