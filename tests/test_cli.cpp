// The command line: exit codes, bad input leaves no file, reruns are byte-identical.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_fixture.h"

namespace {

using namespace sidestep::testing;
using ::testing::HasSubstr;
using Cli = CliTest;

TEST_F(Cli, HelpAndVersion) {
  EXPECT_EQ(sidestep("--help").code, 0);
  EXPECT_EQ(sidestep("--version").code, 0);
  EXPECT_EQ(sidestep("run --help").code, 0);
  EXPECT_EQ(sidestep("").code, 2);
  EXPECT_EQ(sidestep("fly").code, 2);
}

TEST_F(Cli, SameSeedGivesByteIdenticalOutputs) {
  const fs::path a = dir / "a.csv", b = dir / "b.csv", ja = dir / "a.json", jb = dir / "b.json";
  const std::string f = scenarios + "/blocking.toml";
  ASSERT_EQ(sidestep("run " + f + " --seed 3 --csv " + a.string() + " --json " + ja.string()).code, 0);
  ASSERT_EQ(sidestep("run " + f + " --seed 3 --csv " + b.string() + " --json " + jb.string()).code, 0);
  EXPECT_EQ(slurp(a), slurp(b));
  EXPECT_EQ(slurp(ja), slurp(jb));
  EXPECT_THAT(slurp(a).substr(0, 60), HasSubstr("t,id,x,y,heading,desired,nominal,safe,opinion"));
  ASSERT_EQ(sidestep("run " + f + " --seed 4 --json " + jb.string()).code, 0);
  EXPECT_NE(slurp(ja), slurp(jb));
}

TEST_F(Cli, BadInputExitsTwoAndLeavesOutputsAlone) {
  const fs::path json = dir / "out.json", csv = dir / "out.csv";
  std::ofstream(json) << "previous";
  const fs::path bad = dir / "bad.toml";
  std::ofstream(bad) << "[model]\nradius = -1\n";
  const std::string outs = " --json " + json.string() + " --csv " + csv.string();
  for (const std::string& args :
       {"run " + bad.string() + outs, "run /nonexistent.toml" + outs,
        "run " + scenarios + "/symmetric.toml --set model.nope=1" + outs,
        "run " + scenarios + "/symmetric.toml --set model.radius" + outs,
        "run " + scenarios + "/symmetric.toml --seed -4" + outs,
        "run " + scenarios + "/symmetric.toml --bogus" + outs}) {
    const CliOutput r = sidestep(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_FALSE(r.err.empty()) << args;
    EXPECT_EQ(slurp(json), "previous") << args;
    EXPECT_FALSE(fs::exists(csv)) << args;
  }
  EXPECT_THAT(sidestep("run " + bad.string()).err, HasSubstr("bad.toml:2: model.radius: must be > 0"));
  EXPECT_THAT(sidestep("run " + scenarios + "/symmetric.toml --set model.nope=1").err,
              HasSubstr("model.nope: unknown key"));
  // An unwritable output path: exit 2, nothing written.
  EXPECT_EQ(sidestep("run " + scenarios + "/symmetric.toml --json /nonexistent/dir/x.json").code, 2);
  // Only the temp-and-rename leftovers would show up here.
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
}

TEST_F(Cli, CheckFailsWhenTheFilterAloneDeadlocks) {
  // The exact-symmetry, noise-free crossing with the filter alone never arrives.
  const std::string f = scenarios + "/symmetric.toml --no-opinion --set model.noise_std=0 --set sim.duration=60";
  const CliOutput r = sidestep("run " + f + " --check");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(sidestep("run " + scenarios + "/blocking.toml --check").code, 0);
}

}  // namespace
