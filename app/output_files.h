#pragma once
// The files a command writes, checked and opened before any work: `-` is standard
// output for a text output, an empty path, `-` for a binary output or one file named
// twice is a UsageError. Files are temporaries (core/atomic_file.h) until commit().
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "core/atomic_file.h"

namespace sidestep::app {

struct OutputPath {
  std::string option;  // "--csv", "--png saving", ...: names the output in messages
  std::string path;
  bool binary = false;  // PNG, video: never standard output
};

// Throws UsageError for an empty path, `-` for a binary output, `-` twice, or two
// outputs naming one file (also through another spelling: ./a.csv and a.csv).
void check_output_paths(const std::vector<OutputPath>& outputs);

class OutputFiles {
 public:
  // check_output_paths, then a temporary for every file (UsageError if one cannot be made).
  explicit OutputFiles(std::vector<OutputPath> outputs);
  // Where output k goes: its temporary, or std::cout for `-`.
  std::ostream& stream(std::size_t k);
  bool to_stdout(std::size_t k) const { return outputs_[k].path == "-"; }
  bool any_to_stdout() const;
  // Renames every temporary into place, in order; UsageError naming the first failure.
  void commit();

 private:
  std::vector<OutputPath> outputs_;
  std::vector<std::unique_ptr<AtomicFile>> files_;  // null for `-`
};

}  // namespace sidestep::app
