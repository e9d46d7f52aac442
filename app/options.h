#pragma once
// A small command-line reader: flags, options with a value, and positionals.
#include <optional>
#include <string>
#include <vector>

namespace sidestep::app {

struct UsageError {
  std::string message;
};

class Options {
 public:
  Options(std::vector<std::string> args, std::vector<std::string> flags,
          std::vector<std::string> valued, std::vector<std::string> repeatable = {});

  bool has(const std::string& flag) const;
  std::optional<std::string> value(const std::string& name) const;
  std::vector<std::string> values(const std::string& name) const;  // repeatable options
  const std::vector<std::string>& positionals() const { return positionals_; }

  // Numbers with a check that names the option; throw UsageError.
  std::optional<long long> integer(const std::string& name, long long min) const;
  std::optional<double> number(const std::string& name, double min) const;

 private:
  std::vector<std::pair<std::string, std::string>> given_;
  std::vector<std::string> positionals_;
};

// --threads T: an integer from 1 to 256, or fallback when absent.
int thread_count(const Options& opt, int fallback);
// --max-work N: aircraft-steps a command may simulate (core/work_limits.h), at least 1.
double max_work(const Options& opt);

}  // namespace sidestep::app
