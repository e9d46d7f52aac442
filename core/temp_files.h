#pragma once
// Temporary outputs removed when the process is stopped by SIGINT, SIGTERM, SIGHUP or
// SIGPIPE: the handler kills registered child processes (ffmpeg), removes registered
// temporary files and folders with async-signal-safe calls only, then dies of the
// same signal. Registration is lock-free and costs nothing without a signal.
#include <sys/types.h>

namespace sidestep {

// path (a file, or a folder of files) must stay valid until it is unregistered.
// Best effort: past 64 registered paths a new one is not removed on a signal.
void register_temp_path(const char* path);
void unregister_temp_path(const char* path);
void register_temp_child(pid_t pid);
void unregister_temp_child(pid_t pid);

// Installs the handler; entry points call it once at start.
void remove_temps_on_signals();

}  // namespace sidestep
