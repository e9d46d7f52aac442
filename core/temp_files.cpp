#include "temp_files.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <dirent.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace sidestep {

namespace {

// The one exception to "no globals": a signal handler can reach nothing else.
constexpr int kPathSlots = 64, kChildSlots = 4;
std::atomic<const char*> g_paths[kPathSlots];
std::atomic<pid_t> g_children[kChildSlots];
static_assert(std::atomic<const char*>::is_always_lock_free);
static_assert(std::atomic<pid_t>::is_always_lock_free);

template <class T>
void claim(std::atomic<T>* slots, int n, T value, T empty) {
  for (int k = 0; k < n; ++k) {
    T expected = empty;
    if (slots[k].compare_exchange_strong(expected, value)) return;
  }
}

template <class T>
void release(std::atomic<T>* slots, int n, T value, T empty) {
  for (int k = 0; k < n; ++k) {
    T expected = value;
    if (slots[k].compare_exchange_strong(expected, empty)) return;
  }
}

// unlink, or for a folder: unlink its entries (getdents64, no malloc) and rmdir.
void remove_path(const char* path) {
  if (::unlink(path) == 0) return;
  const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  alignas(8) char buf[4096];
  for (ssize_t n; (n = ::getdents64(fd, buf, sizeof buf)) > 0;)
    for (ssize_t at = 0; at < n;) {
      const auto* e = reinterpret_cast<const dirent64*>(buf + at);
      const char* name = e->d_name;
      if (!(name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'))))
        ::unlinkat(fd, name, 0);
      at += e->d_reclen;
    }
  ::close(fd);
  ::rmdir(path);
}

void on_signal(int sig) {
  const int saved = errno;
  for (auto& c : g_children)
    if (const pid_t pid = c.load(); pid > 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, nullptr, 0);  // dead before its files go: it cannot recreate them
    }
  for (auto& p : g_paths)
    if (const char* path = p.load()) remove_path(path);
  errno = saved;
  ::raise(sig);  // SA_RESETHAND: delivered with the default action once we return
}

}  // namespace

void register_temp_path(const char* path) { claim<const char*>(g_paths, kPathSlots, path, nullptr); }
void unregister_temp_path(const char* path) { release<const char*>(g_paths, kPathSlots, path, nullptr); }
void register_temp_child(pid_t pid) { claim<pid_t>(g_children, kChildSlots, pid, 0); }
void unregister_temp_child(pid_t pid) { release<pid_t>(g_children, kChildSlots, pid, 0); }

void remove_temps_on_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sa.sa_flags = SA_RESETHAND;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
    struct sigaction old {};
    // A signal the caller ignores (nohup, a shell's background job) stays ignored.
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    ::sigaction(sig, &sa, nullptr);
  }
}

}  // namespace sidestep
