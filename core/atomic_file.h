#pragma once
// An output file that appears whole or not at all: written to a temporary file
// beside the target and renamed into place on commit(). SIGINT and SIGTERM remove
// the temporary too, where the entry point asked for it (core/temp_files.h).
#include <fstream>
#include <string>

namespace sidestep {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  bool ok() const { return static_cast<bool>(out_); }
  std::ofstream& stream() { return out_; }
  // Flushes and renames; returns an error message naming the path, or "".
  std::string commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace sidestep
