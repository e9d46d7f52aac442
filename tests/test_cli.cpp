// The command line: exit codes, bad input leaves no file, reruns are byte-identical.
#include <gtest/gtest.h>
#include <gmock/gmock.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct Result {
  int code;
  std::string err;
};

Result sidestep(const std::string& args) {
  const fs::path err = fs::temp_directory_path() / ("sidestep_cli_err_" + std::to_string(::getpid()));
  const std::string cmd = std::string(SIDESTEP_BIN) + "/sidestep " + args + " >/dev/null 2>" + err.string();
  const int status = std::system(cmd.c_str());
  std::ifstream in(err);
  std::stringstream text;
  text << in.rdbuf();
  fs::remove(err);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("sidestep_cli_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
  const std::string scenarios = SIDESTEP_SCENARIOS;
};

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
    const Result r = sidestep(args);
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
  const Result r = sidestep("run " + f + " --check");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(sidestep("run " + scenarios + "/blocking.toml --check").code, 0);
}

}  // namespace
