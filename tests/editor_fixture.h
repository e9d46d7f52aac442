#pragma once
// Shared by the editor tests: run sidestep-editor under Xvfb on a script, in a
// scratch folder of its own (its working directory and its config home, so that the
// recent-files list of the user running the tests is never touched).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

#include "render/image_io.h"

namespace sidestep::testing {

namespace fs = std::filesystem;

inline const std::string kBin = SIDESTEP_BIN;
inline const std::string kScenarios = SIDESTEP_SCENARIOS;

inline int exit_code(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline bool have_xvfb() { return exit_code("command -v xvfb-run >/dev/null 2>&1") == 0; }

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

struct EditorDir {
  fs::path path;
  EditorDir() {
    path = fs::temp_directory_path() /
           ("sidestep-editor-test-" + std::to_string(getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path / "config");
  }
  ~EditorDir() { fs::remove_all(path); }
  fs::path write(const std::string& name, const std::string& text) const {
    fs::create_directories((path / name).parent_path());
    std::ofstream(path / name) << text;
    return path / name;
  }
  // The first X display xvfb-run tries: apart per test process, since two xvfb-run -a
  // started at once (ctest -j2) both pick :99 and one fails.
  static int display_start() { return 100 + static_cast<int>(::getpid() % 20000) * 3; }
  // xvfb-run's options: the first display to try, and the X authority file in this
  // folder. Without -f it makes a temporary folder of its own and, under load, its
  // `rm -r` of it can fail as the editor exits, which turns any exit code into 5.
  std::string xvfb_options() const {
    return "-a -n " + std::to_string(display_start()) + " -f '" + (path / "Xauthority").string() + "'";
  }
  // sidestep-editor ARGS in this folder, under Xvfb; stderr into err.txt.
  std::string editor(const std::string& args) const {
    return "cd '" + path.string() + "' && XDG_CONFIG_HOME='" + (path / "config").string() +
           "' xvfb-run " + xvfb_options() + " -s '-screen 0 1600x1000x24' " +
           kBin + "/sidestep-editor " + args + " 2>'" +
           (path / "err.txt").string() + "'";
  }
  // Runs the script on the scenario; returns the exit code (stderr in err()).
  int run(const std::string& scenario, const std::string& script_text, const std::string& options = "") const {
    const fs::path script = write("test.script", script_text);
    return exit_code(editor(scenario + " --script " + script.string() + " " + options));
  }
  std::string err() const { return read_text(path / "err.txt"); }
};

// Fraction of pixels within tol (per channel) of the colour.
inline double fraction_near(const render::Image& img, int r, int g, int b, int tol) {
  std::size_t hits = 0;
  for (std::size_t k = 0; k + 3 < img.rgba.size(); k += 4)
    if (std::abs(img.rgba[k] - r) <= tol && std::abs(img.rgba[k + 1] - g) <= tol &&
        std::abs(img.rgba[k + 2] - b) <= tol)
      ++hits;
  return static_cast<double>(hits) / static_cast<double>(img.rgba.size() / 4);
}

inline render::Image read_image(const fs::path& png) {
  render::Image img;
  std::string error;
  EXPECT_TRUE(render::read_png(png.string(), img, error)) << error;
  return img;
}

}  // namespace sidestep::testing
