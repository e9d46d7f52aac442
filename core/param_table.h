#pragma once
// The table of scenario parameters, made from the rows of core/params.h: one entry per
// key, with typed access to its field in a Scenario. The reader, the writer, the checks,
// `--set`, the editor and `sidestep keys` all walk this one table.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

#include "param_rules.h"
#include "params.h"

namespace sidestep {

enum class Section : unsigned char { top, sim, model, opinion, aircraft };

// The TOML table of a section: "" (top level), "sim", ..., "aircraft" ([[aircraft]]).
std::string_view section_name(Section s);

// How a value is spelled in the file; the order is that of FieldRef's alternatives.
enum class Kind : unsigned char { number, optional_number, integer, flag, text, point, choice };

// An enum field, reached through its index in Rule::choices.
template <bool Const>
struct ChoiceRefT {
  std::conditional_t<Const, const void*, void*> field;
  int (*get)(const void* field);
  void (*set)(void* field, int index);
};

template <bool Const, class T>
using FieldPtr = std::conditional_t<Const, const T*, T*>;

// A pointer to one field of a Scenario, typed by its kind.
template <bool Const>
using FieldRefT = std::variant<FieldPtr<Const, double>, FieldPtr<Const, std::optional<double>>,
                               FieldPtr<Const, unsigned long long>, FieldPtr<Const, bool>,
                               FieldPtr<Const, std::string>, FieldPtr<Const, Vec2>,
                               ChoiceRefT<Const>>;
using FieldRef = FieldRefT<false>;
using ConstFieldRef = FieldRefT<true>;

struct Param {
  Section section;
  std::string_view key;   // within its section: "dt"
  Kind kind;
  std::string_view unit;  // "s", "m/s", "-" (none); "" for flags, text, integers, choices
  Rule rule;
  std::string_view help;
  // The field in s (aircraft: in s.aircraft[i]; i is ignored elsewhere).
  FieldRef (*field)(Scenario& s, std::size_t i);
  ConstFieldRef (*const_field)(const Scenario& s, std::size_t i);

  // "sim.dt", "name", or for aircraft i "aircraft.3.speed" (i unset: "aircraft.speed").
  std::string dotted(std::optional<std::size_t> aircraft = std::nullopt) const;
};

// Every parameter, section by section in file order: top level, [sim], [model],
// [opinion], then the keys of one [[aircraft]] table.
std::span<const Param> all_params();
std::span<const Param> params_of(Section s);

// The parameter a --set key names: "model.radius", "aircraft.2.heading", or a
// coordinate "aircraft.2.start_x" (component 0) / "_y" (1) of a point. Nothing if the
// key names no parameter (the index is not checked against any scenario).
struct ParamPath {
  const Param* param = nullptr;
  std::optional<std::size_t> aircraft;
  int component = -1;  // 0 or 1: x or y of a point; -1: the whole value
  std::string dotted() const;  // the key in its canonical form
};
std::optional<ParamPath> find_param(std::string_view key);

// The finite values a number (or each coordinate of a point) of p may take in s: the
// rule's bound, and a relation (sensing_radius > radius) against the other value now.
// inf, where the rule allows it, is not in the range (the editor switches it apart).
struct ValueRange {
  double lo, hi;
};
ValueRange valid_range(const Param& p, const Scenario& s, std::size_t i = 0);

// Whether a and b hold the same value of p (aircraft i of each for aircraft keys).
bool same_value(const Param& p, const Scenario& a, const Scenario& b, std::size_t i = 0);

}  // namespace sidestep
