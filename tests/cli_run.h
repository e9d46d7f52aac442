#pragma once
// Runs build/bin/sidestep through the shell, in a folder, capturing its output.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace sidestep::testing {

struct CliResult {
  int code = -1;  // the exit code; -1 if killed by a signal (a crash)
  std::string out, err;
};

inline std::string slurp_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `sidestep ARGS` run in `dir` (the current folder if empty).
inline CliResult run_sidestep(const std::string& args, const std::filesystem::path& dir = {}) {
  namespace fs = std::filesystem;
  const fs::path base = fs::temp_directory_path() / ("sidestep_cli_" + std::to_string(::getpid()));
  const std::string cd = dir.empty() ? "" : "cd '" + dir.string() + "' && ";
  const std::string cmd = cd + std::string(SIDESTEP_BIN) + "/sidestep " + args + " >" +
                          base.string() + ".out 2>" + base.string() + ".err";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp_file(base.string() + ".out");
  r.err = slurp_file(base.string() + ".err");
  fs::remove(base.string() + ".out"), fs::remove(base.string() + ".err");
  return r;
}

}  // namespace sidestep::testing
