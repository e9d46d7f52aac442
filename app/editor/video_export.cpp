#include "video_export.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/scenario_io.h"

extern char** environ;

namespace sidestep::editor {

namespace {

// Runs argv with stdout and stderr into a pipe; feeds each line to on_line; returns
// the exit status (-1: did not start or was killed).
template <class OnLine>
int run_reading_lines(const std::vector<std::string>& argv, std::atomic<int>& pid_out, OnLine on_line) {
  int fds[2];
  if (pipe(fds) != 0) return -1;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (spawned != 0) {
    close(fds[0]);
    return -1;
  }
  pid_out = pid;
  if (std::FILE* in = fdopen(fds[0], "r")) {
    char line[1024];
    while (std::fgets(line, sizeof line, in)) on_line(std::string(line));
    std::fclose(in);
  } else {
    close(fds[0]);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  pid_out = 0;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

VideoExport::~VideoExport() {
  if (worker.joinable()) worker.join();
}

std::string start_video_export(VideoExport& v, const std::string& sidestep_binary,
                               const Scenario& s, const std::string& out, const VideoSettings& settings) {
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
  std::vector<std::string> argv = {sidestep_binary, "render", scenario_path, "--out", out, "--progress-lines",
                                   "--width", std::to_string(settings.width), "--height",
                                   std::to_string(settings.height)};
  if (settings.compare) argv.push_back("--compare");
  v.frames_done = 0;
  v.frames_total = 0;
  v.first_frame_at = -1.0;
  v.started = std::chrono::steady_clock::now();
  v.out = out;
  {
    std::lock_guard<std::mutex> lock(v.mutex);
    v.cancelled = false;
  }
  v.running = true;
  v.worker = std::thread([&v, argv, scenario_path, out] {
    std::string output;
    const int code = run_reading_lines(argv, v.pid, [&](const std::string& line) {
      long done = 0, total = 0;
      if (std::sscanf(line.c_str(), "progress %ld/%ld", &done, &total) == 2) {
        if (v.first_frame_at < 0) v.first_frame_at = export_progress(v).elapsed;
        v.frames_total = total;
        v.frames_done = done;
      } else {
        output += line;
      }
    });
    std::remove(scenario_path.c_str());
    std::lock_guard<std::mutex> lock(v.mutex);
    v.result_is_error = code != 0 && !v.cancelled;
    if (v.cancelled) v.result = "export of " + out + " cancelled";
    else if (code == 0) v.result = "exported " + out;
    else v.result = "export failed (sidestep render exit " + std::to_string(code) + "): " + output;
    v.running = false;
  });
  return "";
}

ExportProgress export_progress(const VideoExport& v) {
  ExportProgress p;
  p.done = v.frames_done;
  p.total = v.frames_total;
  p.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - v.started).count();
  // The frames' rate since the first one (before it, the runs were being simulated).
  const double first = v.first_frame_at;
  if (p.total > 0 && p.done > 1 && first >= 0)
    p.remaining = (p.elapsed - first) / static_cast<double>(p.done - 1) * static_cast<double>(p.total - p.done);
  return p;
}

void cancel_video_export(VideoExport& v) {
  {
    std::lock_guard<std::mutex> lock(v.mutex);
    v.cancelled = true;
  }
  if (const int pid = v.pid; pid > 0) kill(pid, SIGTERM);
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
