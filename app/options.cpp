#include "options.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "core/printed.h"
#include "core/work_limits.h"

namespace sidestep::app {

static bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

Options::Options(std::vector<std::string> args, std::vector<std::string> flags,
                 std::vector<std::string> valued, std::vector<std::string> repeatable) {
  for (std::size_t k = 0; k < args.size(); ++k) {
    std::string a = args[k];
    if (a.size() < 2 || a[0] != '-' || a == "-") {
      positionals_.push_back(a);
      continue;
    }
    std::string inline_value;
    bool has_inline = false;
    if (const auto eq = a.find('='); eq != std::string::npos && a.rfind("--", 0) == 0) {
      inline_value = a.substr(eq + 1), a = a.substr(0, eq), has_inline = true;
    }
    if (contains(flags, a) && !has_inline) {
      given_.emplace_back(a, "");
    } else if (contains(valued, a) || contains(repeatable, a)) {
      if (!has_inline && k + 1 >= args.size()) throw UsageError{a + ": expects a value"};
      const std::string v = has_inline ? inline_value : args[++k];
      if (!contains(repeatable, a) &&
          std::any_of(given_.begin(), given_.end(), [&](auto& g) { return g.first == a; }))
        throw UsageError{a + ": given twice"};
      given_.emplace_back(a, v);
    } else {
      throw UsageError{"unknown option '" + a + "'"};
    }
  }
}

bool Options::has(const std::string& flag) const {
  return std::any_of(given_.begin(), given_.end(), [&](auto& g) { return g.first == flag; });
}

std::optional<std::string> Options::value(const std::string& name) const {
  for (auto& [k, v] : given_)
    if (k == name) return v;
  return std::nullopt;
}

std::vector<std::string> Options::values(const std::string& name) const {
  std::vector<std::string> out;
  for (auto& [k, v] : given_)
    if (k == name) out.push_back(v);
  return out;
}

std::optional<long long> Options::integer(const std::string& name, long long min) const {
  const auto v = value(name);
  if (!v) return std::nullopt;
  long long out = 0;
  const auto [ptr, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
  if (ec != std::errc{} || ptr != v->data() + v->size())
    throw UsageError{name + ": expected an integer, got '" + *v + "'"};
  if (out < min) throw UsageError{name + ": must be at least " + std::to_string(min)};
  return out;
}

std::optional<double> Options::number(const std::string& name, double min) const {
  const auto v = value(name);
  if (!v) return std::nullopt;
  char* end = nullptr;
  const double out = std::strtod(v->c_str(), &end);
  if (v->empty() || *end != '\0' || !std::isfinite(out))
    throw UsageError{name + ": expected a number, got '" + *v + "'"};
  if (out < min) throw UsageError{name + ": must be at least " + shortest(min)};
  return out;
}

}  // namespace sidestep::app

namespace sidestep::app {

int thread_count(const Options& opt, int fallback) {
  const long long t = opt.integer("--threads", 1).value_or(fallback);
  if (t > 256) throw UsageError{"--threads: at most 256"};
  return static_cast<int>(t);
}

double max_work(const Options& opt) { return opt.number("--max-work", 1.0).value_or(kDefaultMaxWork); }

}  // namespace sidestep::app
