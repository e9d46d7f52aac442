#include "atomic_file.h"

#include <cstdio>
#include <unistd.h>

#include "temp_files.h"

namespace sidestep {

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), tmp_(path_ + ".tmp." + std::to_string(::getpid())) {
  register_temp_path(tmp_.c_str());  // before the file exists: a signal leaves nothing
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::remove(tmp_.c_str());
  unregister_temp_path(tmp_.c_str());
}

std::string AtomicFile::commit() {
  if (!out_) return path_ + ": cannot write the output file";
  out_.flush();
  out_.close();
  if (out_.fail()) return path_ + ": write failed";
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
    return path_ + ": cannot move the finished file into place";
  unregister_temp_path(tmp_.c_str());
  committed_ = true;
  return "";
}

}  // namespace sidestep
