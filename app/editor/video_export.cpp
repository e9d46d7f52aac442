#include "video_export.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>

#include "core/scenario_io.h"

namespace sidestep::editor {

namespace {

std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs the command, returns its exit status and everything it printed.
int run_capturing(const std::string& command, std::string& output) {
  std::FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe)) output += buf;
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

VideoExport::~VideoExport() {
  if (worker.joinable()) worker.join();
}

std::string start_video_export(VideoExport& v, const std::string& sidestep_binary,
                               const Scenario& s, const std::string& out, bool compare) {
  if (v.running) return "an export is already running";
  if (out.empty()) return "export: no output file given";
  if (const std::string problem = validate_scenario(s); !problem.empty())
    return "export: the scenario cannot run (" + problem + ")";
  char tmp[] = "/tmp/sidestep-editor-export-XXXXXX.toml";
  const int fd = mkstemps(tmp, 5);
  if (fd < 0) return "export: cannot create a temporary scenario file";
  close(fd);
  const std::string scenario_path = tmp;
  if (std::string error = write_file_atomically(scenario_path, to_toml(s)); !error.empty())
    return "export: " + error;
  if (v.worker.joinable()) v.worker.join();
  const std::string command = shell_quoted(sidestep_binary) + " render " +
                              shell_quoted(scenario_path) + " --out " + shell_quoted(out) +
                              (compare ? " --compare" : "");
  v.running = true;
  v.worker = std::thread([&v, command, scenario_path, out] {
    std::string output;
    const int code = run_capturing(command, output);
    std::remove(scenario_path.c_str());
    std::lock_guard<std::mutex> lock(v.mutex);
    v.result_is_error = code != 0;
    v.result = code == 0 ? "exported " + out
                         : "export failed (sidestep render exit " + std::to_string(code) +
                               "): " + output;
    v.running = false;
  });
  return "";
}

bool take_video_result(VideoExport& v, std::string& message, bool& is_error) {
  if (v.running) return false;
  std::lock_guard<std::mutex> lock(v.mutex);
  if (v.result.empty()) return false;
  message = std::move(v.result);
  v.result.clear();
  is_error = v.result_is_error;
  return true;
}

}  // namespace sidestep::editor
