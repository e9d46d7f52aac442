#pragma once
// The RULE column of the parameter rows (core/params.h): which values a parameter may
// hold, and the few facts about it that the reader, the checks and the editor need.
// Plain constexpr data; the checks that apply it are in core/scenario_check.cpp.
#include <cstddef>
#include <limits>
#include <span>
#include <string_view>

namespace sidestep {

struct Scenario;

struct Rule {
  enum class Bound : unsigned char { none, above, at_least };
  Bound bound = Bound::none;  // numbers: none = any finite number, else > or >= `low`
  double low = 0.0;
  double high = std::numeric_limits<double>::infinity();  // finite: at most this (within())
  bool inf_ok = false;         // +inf is allowed and means "off"
  double finite_example = 0.0; // a typical finite value, where inf_ok (the editor's switch)
  std::string_view greater_than;  // "" or the key of a number this one must exceed
  std::string_view at_most_text;  // "" or what this number may not exceed ("sim.duration")
  double (*at_most_value)(const Scenario&, std::size_t aircraft) = nullptr;  // ... its value
  bool is_required = false;    // the file must give it (no default)
  bool is_restarting = false;  // it fixes the run from t = 0: changing it restarts a live run
  std::string_view absent_text;  // "" or what an optional value means when absent (docs)
  double (*absent_value)(const Scenario&, std::size_t aircraft) = nullptr;  // ... and its value
  std::span<const std::string_view> choices;  // a choice: its names, in enum order

  constexpr Rule or_inf(double example) const {
    Rule r = *this;
    r.inf_ok = true, r.finite_example = example;
    return r;
  }
  constexpr Rule above(std::string_view key) const {
    Rule r = *this;
    r.greater_than = key;
    return r;
  }
  // At most value(s, i), named by text: a bound that follows other values.
  constexpr Rule at_most(std::string_view text,
                         double (*value)(const Scenario&, std::size_t)) const {
    Rule r = *this;
    r.at_most_text = text, r.at_most_value = value;
    return r;
  }
  constexpr Rule required() const {
    Rule r = *this;
    r.is_required = true;
    return r;
  }
  constexpr Rule restarts() const {
    Rule r = *this;
    r.is_restarting = true;
    return r;
  }
  constexpr Rule absent(std::string_view text,
                        double (*value)(const Scenario&, std::size_t) = nullptr) const {
    Rule r = *this;
    r.absent_text = text, r.absent_value = value;
    return r;
  }
};

// The builders the rows use (names kept short: the rows are read as a table).
namespace rules {

constexpr Rule any() { return {}; }
constexpr Rule finite() { return {}; }
constexpr Rule positive() {
  Rule r;
  r.bound = Rule::Bound::above;
  return r;
}
constexpr Rule at_least(double low) {
  Rule r;
  r.bound = Rule::Bound::at_least, r.low = low;
  return r;
}
// From low to high, both included.
constexpr Rule within(double low, double high) {
  Rule r = at_least(low);
  r.high = high;
  return r;
}
// A string that must be one of names (an enum field, in the enum's order).
constexpr Rule one_of(std::span<const std::string_view> names) {
  Rule r;
  r.choices = names;
  return r;
}

}  // namespace rules

}  // namespace sidestep
