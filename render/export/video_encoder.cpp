#include "video_encoder.h"

#include "core/temp_files.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace sidestep::outputs {

std::string find_ffmpeg() {
  if (const char* env = std::getenv("SIDESTEP_FFMPEG"); env && *env)
    return ::access(env, X_OK) == 0 ? env : "";
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, end - start);
    const std::string candidate = (dir.empty() ? "." : dir) + "/ffmpeg";
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    start = end + 1;
  }
  return "";
}

VideoEncoder::~VideoEncoder() { abandon(); }

void VideoEncoder::abandon() {
  if (pipe_ >= 0) ::close(pipe_), pipe_ = -1;
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    unregister_temp_child(pid_);
    pid_ = -1;
  }
  if (!tmp_.empty()) std::remove(tmp_.c_str()), unregister_temp_path(tmp_.c_str()), tmp_.clear();
}

std::string VideoEncoder::start(const std::string& ffmpeg, const std::string& path, int width,
                                int height, double fps) {
  path_ = path;
  tmp_ = path + ".tmp." + std::to_string(::getpid());
  register_temp_path(tmp_.c_str());
  // Fail fast (and leave nothing) when the place cannot be written.
  const int probe = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (probe < 0) {
    unregister_temp_path(tmp_.c_str());
    tmp_.clear();
    return path + ": cannot write the output file (" + std::strerror(errno) + ")";
  }
  ::close(probe);

  int fds[2];
  if (::pipe(fds) != 0) return "cannot create a pipe to ffmpeg";
  char size[32], rate[32];
  std::snprintf(size, sizeof size, "%dx%d", width, height);
  std::snprintf(rate, sizeof rate, "%.6g", fps);
  const char* argv[] = {ffmpeg.c_str(), "-hide_banner", "-loglevel", "error", "-y",
                        "-f", "rawvideo", "-pix_fmt", "rgba", "-s", size, "-r", rate,
                        "-i", "-", "-an", "-c:v", "libx264", "-preset", "veryfast",
                        "-crf", "20", "-pix_fmt", "yuv420p", "-movflags", "+faststart",
                        "-f", "mp4", tmp_.c_str(), nullptr};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr,
                             const_cast<char* const*>(argv), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    return ffmpeg + ": cannot start (" + std::strerror(rc) + ")";
  }
  pid_ = pid;
  register_temp_child(pid_);
  pipe_ = fds[1];
  ::fcntl(pipe_, F_SETFD, FD_CLOEXEC);
  return "";
}

std::string VideoEncoder::write(const std::vector<std::uint8_t>& rgba) {
  const std::uint8_t* p = rgba.data();
  std::size_t left = rgba.size();
  while (left > 0) {
    const ssize_t n = ::write(pipe_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return path_ + ": ffmpeg stopped accepting frames";
    p += n, left -= static_cast<std::size_t>(n);
  }
  return "";
}

std::string VideoEncoder::finish() {
  ::close(pipe_), pipe_ = -1;
  int status = 0;
  ::waitpid(pid_, &status, 0);
  unregister_temp_child(pid_);
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    abandon();
    return path_ + ": ffmpeg failed to encode the video";
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    abandon();
    return path_ + ": cannot move the finished video into place";
  }
  unregister_temp_path(tmp_.c_str());
  tmp_.clear();
  return "";
}

}  // namespace sidestep::outputs
