// What the command line says: `help CMD` is `CMD --help`, a time past the run's end
// is an error that gives the run's length, every file written is named once on
// stderr (and nothing under --quiet), and progress stays off when stderr is no terminal.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "cli_fixture.h"

namespace {

using namespace sidestep::testing;
using ::testing::HasSubstr;
using ::testing::Not;
using CliMessages = CliTest;

// Counts the lines of text that contain what.
int lines_with(const std::string& text, const std::string& what) {
  std::istringstream in(text);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.find(what) != std::string::npos;
  return n;
}

TEST_F(CliMessages, HelpCommandIsTheCommandsOwnHelp) {
  for (const char* cmd : {"run", "render", "sweep", "merge", "map", "reproduce", "bifurcation", "bench", "keys"}) {
    const CliOutput a = sidestep(std::string("help ") + cmd), b = sidestep(std::string(cmd) + " --help");
    EXPECT_EQ(a.code, 0) << cmd;
    EXPECT_EQ(a.out, b.out) << cmd;
    EXPECT_THAT(a.out, HasSubstr(std::string("usage: sidestep ") + cmd)) << cmd;
  }
  const CliOutput general = sidestep("help");
  EXPECT_EQ(general.code, 0);
  EXPECT_THAT(general.out, HasSubstr("commands:"));
  const CliOutput unknown = sidestep("help fly");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_THAT(unknown.err, HasSubstr("unknown command 'fly'"));
}

TEST_F(CliMessages, ANumberBelowItsBoundNamesTheBoundAsWritten) {
  // The bound reads as a number a user would write, not as printf's 0.000000.
  const CliOutput gap = sidestep("crowds --merge-gap -1");
  EXPECT_EQ(gap.code, 2);
  EXPECT_THAT(gap.err, HasSubstr("--merge-gap: must be at least 0\n"));
  const CliOutput time = sidestep("inspect " + scenarios + "/symmetric.toml --aircraft 0 --time -0.5");
  EXPECT_EQ(time.code, 2);
  EXPECT_THAT(time.err, HasSubstr("--time: must be at least 0\n"));
}

TEST_F(CliMessages, RenderTimePastTheEndIsAnErrorGivingTheLength) {
  const std::string png = path("late.png");
  const CliOutput late = sidestep("render " + scenarios + "/symmetric.toml --time 100 --out " + png);
  EXPECT_EQ(late.code, 2);
  // The run's length, from the run itself: the same as `run --json`'s "time".
  const CliOutput summary = sidestep("run " + scenarios + "/symmetric.toml --json -");
  ASSERT_EQ(summary.code, 0);
  const auto at = summary.out.find("\"time\": ");
  ASSERT_NE(at, std::string::npos) << summary.out;
  const double length = std::stod(summary.out.substr(at + 8));
  char expected[64];
  std::snprintf(expected, sizeof expected, "lasts %.2f s", length);
  EXPECT_THAT(late.err, HasSubstr("--time 100: past the end of the run"));
  EXPECT_THAT(late.err, HasSubstr(expected));
  EXPECT_FALSE(fs::exists(png)) << "nothing written";
  EXPECT_TRUE(fs::is_empty(dir)) << "no temporary file left";

  const CliOutput in_range = sidestep("render " + scenarios + "/symmetric.toml --time 10 --width 320 --height 200 --out " + png);
  EXPECT_EQ(in_range.code, 0) << in_range.err;
  EXPECT_TRUE(fs::exists(png));
}

TEST_F(CliMessages, EveryFileWrittenIsNamedOnceOnStderr) {
  const std::string sym = scenarios + "/symmetric.toml", spec = scenarios + "/sweep-paper.toml";
  struct Case {
    std::string args;
    std::vector<std::string> files;
  };
  const std::vector<Case> cases = {
      {"run " + sym + " --csv " + path("t.csv") + " --json " + path("s.json"), {path("t.csv"), path("s.json")}},
      {"sweep " + spec + " --runs 2 --threads 1 --csv " + path("a.csv") + " --json " + path("a.json"),
       {path("a.csv"), path("a.json")}},
      {"merge " + path("a.csv") + " --csv " + path("m.csv") + " --json " + path("m.json"),
       {path("m.csv"), path("m.json")}},
      {"map " + scenarios + "/blocking.toml --x opinion.k1=1:2:2 --y opinion.k2=0.1:0.2:2 --threads 1 --csv " +
           path("map.csv") + " --png saving=" + path("map.png"),
       {path("map.csv"), path("map.png")}},
      {"render " + sym + " --width 320 --height 200 --out " + path("r.png"), {path("r.png")}},
      {"bifurcation --steps 20 --json " + path("b.json") + " --out " + path("b.png"),
       {path("b.json"), path("b.png")}},
      {"keys --update " + path("format.md"), {path("format.md")}},
  };
  // keys --update rewrites the generated table of a copy of docs/scenario-format.md.
  std::ofstream(dir / "format.md") << slurp(fs::path(SIDESTEP_DOCS) / "scenario-format.md");
  for (const Case& c : cases) {
    const CliOutput o = sidestep(c.args);
    ASSERT_EQ(o.code, 0) << c.args << "\n" << o.err;
    const std::string command = c.args.substr(0, c.args.find(' '));
    for (const std::string& f : c.files) {
      EXPECT_TRUE(fs::exists(f)) << f;
      EXPECT_EQ(lines_with(o.err, "sidestep " + command + ": wrote " + f + " ("), 1) << c.args << "\n" << o.err;
      EXPECT_THAT(o.out, Not(HasSubstr("wrote"))) << "stdout stays the summary: " << c.args;
    }
    EXPECT_EQ(lines_with(o.err, "wrote"), static_cast<int>(c.files.size())) << c.args << "\n" << o.err;
    EXPECT_THAT(o.err, Not(HasSubstr("\r"))) << "no progress bar when stderr is not a terminal";

    const CliOutput quiet = sidestep(c.args + " --quiet");
    ASSERT_EQ(quiet.code, 0) << c.args << " --quiet\n" << quiet.err;
    EXPECT_THAT(quiet.err, Not(HasSubstr("wrote"))) << c.args << " --quiet";
  }
  // JSON on stdout: nothing else there, and no "wrote -".
  const CliOutput to_stdout = sidestep("run " + sym + " --json -");
  EXPECT_EQ(to_stdout.out.front(), '{');
  EXPECT_THAT(to_stdout.err, Not(HasSubstr("wrote")));
}

TEST_F(CliMessages, ProgressLinesOnlyWhenAskedFor) {
  const std::string video = path("frames");
  const std::string args = "render " + scenarios + "/symmetric.toml --width 64 --height 48 --fps 2 --out " + video;
  const CliOutput plain = sidestep(args);
  ASSERT_EQ(plain.code, 0) << plain.err;
  EXPECT_EQ(lines_with(plain.err, "progress "), 0);
  fs::remove_all(video);
  const CliOutput lines = sidestep(args + " --progress-lines");
  ASSERT_EQ(lines.code, 0) << lines.err;
  const int frames = static_cast<int>(std::distance(fs::directory_iterator(video), fs::directory_iterator{}));
  EXPECT_GT(frames, 10);
  EXPECT_EQ(lines_with(lines.err, "progress "), frames);
  EXPECT_EQ(lines_with(lines.err, "progress " + std::to_string(frames) + "/" + std::to_string(frames)), 1);
  fs::remove_all(video);
  const CliOutput quiet = sidestep(args + " --progress-lines --quiet");
  EXPECT_EQ(lines_with(quiet.err, "progress "), 0);
}

}  // namespace

namespace {

TEST_F(CliMessages, ReproduceNamesEveryFigureAndTheReport) {
  const CliOutput o = sidestep("reproduce --quick --threads 2 --out " + path("repro"));
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string report = slurp(dir / "repro" / "REPORT.md");
  int figures = 0;
  for (std::size_t at = report.find("]("); at != std::string::npos; at = report.find("](", at + 2)) {
    const std::string file = report.substr(at + 2, report.find(')', at) - at - 2);
    if (file.size() < 4 || file.substr(file.size() - 4) != ".png") continue;
    ++figures;
    EXPECT_TRUE(fs::exists(dir / "repro" / file)) << file;
    EXPECT_EQ(lines_with(o.err, "sidestep reproduce: wrote " + path("repro") + "/" + file + " (figure)"), 1) << file;
  }
  EXPECT_GT(figures, 10);
  EXPECT_EQ(lines_with(o.err, "sidestep reproduce: wrote " + path("repro") + "/REPORT.md (the report, with its " +
                                  std::to_string(figures) + " figures"),
            1)
      << o.err;
  EXPECT_THAT(o.out, Not(HasSubstr("wrote")));
}

}  // namespace
