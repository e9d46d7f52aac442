#include "output_files.h"

#include <filesystem>
#include <iostream>

#include "options.h"

namespace sidestep::app {

namespace fs = std::filesystem;

void check_output_paths(const std::vector<OutputPath>& outputs) {
  std::vector<std::pair<fs::path, const OutputPath*>> seen;
  const OutputPath* on_stdout = nullptr;
  for (const OutputPath& o : outputs) {
    if (o.path.empty()) throw UsageError{o.option + ": empty path"};
    if (o.path == "-") {
      if (o.binary)
        throw UsageError{o.option + ": '-' (standard output) is only for text outputs; give a file"};
      if (on_stdout)
        throw UsageError{o.option + " -: standard output is already taken by " + on_stdout->option};
      on_stdout = &o;
      continue;
    }
    std::error_code ec;
    fs::path p = fs::weakly_canonical(fs::absolute(o.path, ec), ec);
    if (ec) p = fs::absolute(o.path).lexically_normal();
    for (const auto& [q, other] : seen)
      if (q == p)
        throw UsageError{o.option + " " + o.path + ": the same file as " + other->option + " " +
                         other->path};
    seen.emplace_back(p, &o);
  }
}

OutputFiles::OutputFiles(std::vector<OutputPath> outputs) : outputs_(std::move(outputs)) {
  check_output_paths(outputs_);
  for (const OutputPath& o : outputs_) {
    if (o.path == "-") {
      files_.emplace_back();
      continue;
    }
    files_.push_back(std::make_unique<AtomicFile>(o.path));
    if (!files_.back()->ok()) throw UsageError{o.path + ": cannot write the output file"};
  }
}

std::ostream& OutputFiles::stream(std::size_t k) {
  return files_[k] ? files_[k]->stream() : std::cout;
}

bool OutputFiles::any_to_stdout() const {
  for (std::size_t k = 0; k < outputs_.size(); ++k)
    if (to_stdout(k)) return true;
  return false;
}

void OutputFiles::commit() {
  std::cout.flush();
  for (auto& f : files_)
    if (f)
      if (const std::string err = f->commit(); !err.empty()) throw UsageError{err};
}

}  // namespace sidestep::app
