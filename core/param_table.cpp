// The parameter rows of core/params.h expanded into the table of core/param_table.h.
#include "param_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

namespace sidestep {

namespace {

using namespace rules;  // the builders the RULE column uses

template <class T>
constexpr Kind kind_of() {
  if constexpr (std::is_enum_v<T>) return Kind::choice;
  else if constexpr (std::is_same_v<T, double>) return Kind::number;
  else if constexpr (std::is_same_v<T, std::optional<double>>) return Kind::optional_number;
  else if constexpr (std::is_same_v<T, unsigned long long>) return Kind::integer;
  else if constexpr (std::is_same_v<T, bool>) return Kind::flag;
  else if constexpr (std::is_same_v<T, std::string>) return Kind::text;
  else {
    static_assert(std::is_same_v<T, Vec2>, "a parameter type the table does not know");
    return Kind::point;
  }
}

template <class E>
int enum_index(const void* field) {
  return static_cast<int>(*static_cast<const E*>(field));
}
template <class E>
void set_enum(void* field, int index) {
  *static_cast<E*>(field) = static_cast<E>(index);
}

template <class T>
FieldRef ref_of(T& field) {
  if constexpr (std::is_enum_v<T>) return ChoiceRefT<false>{&field, enum_index<T>, set_enum<T>};
  else return FieldRef(&field);
}
template <class T>
ConstFieldRef const_ref_of(const T& field) {
  if constexpr (std::is_enum_v<T>) return ChoiceRefT<true>{&field, enum_index<T>, set_enum<T>};
  else return ConstFieldRef(&field);
}

// The struct that holds a section's fields.
#define SIDESTEP_FIELDS_OF_top(s, i) (s)
#define SIDESTEP_FIELDS_OF_sim(s, i) (s).sim
#define SIDESTEP_FIELDS_OF_model(s, i) (s).model
#define SIDESTEP_FIELDS_OF_opinion(s, i) (s).opinion
#define SIDESTEP_FIELDS_OF_aircraft(s, i) (s).aircraft[i]

#define SIDESTEP_PARAM_ENTRY(SECTION, TYPE, KEY, DEFAULT, UNIT, RULE, HELP)                  \
  Param{Section::SECTION, #KEY, kind_of<TYPE>(), UNIT, RULE, HELP,                          \
        [](Scenario& s, [[maybe_unused]] std::size_t i) {                                   \
          return ref_of(SIDESTEP_FIELDS_OF_##SECTION(s, i).KEY);                            \
        },                                                                                  \
        [](const Scenario& s, [[maybe_unused]] std::size_t i) {                             \
          return const_ref_of(SIDESTEP_FIELDS_OF_##SECTION(s, i).KEY);                      \
        }},
#define SIDESTEP_TOP_ENTRY(...) SIDESTEP_PARAM_ENTRY(top, __VA_ARGS__)
#define SIDESTEP_SIM_ENTRY(...) SIDESTEP_PARAM_ENTRY(sim, __VA_ARGS__)
#define SIDESTEP_MODEL_ENTRY(...) SIDESTEP_PARAM_ENTRY(model, __VA_ARGS__)
#define SIDESTEP_OPINION_ENTRY(...) SIDESTEP_PARAM_ENTRY(opinion, __VA_ARGS__)
#define SIDESTEP_AIRCRAFT_ENTRY(...) SIDESTEP_PARAM_ENTRY(aircraft, __VA_ARGS__)

const Param kParams[] = {
    SIDESTEP_SCENARIO_PARAMS(SIDESTEP_TOP_ENTRY)
    SIDESTEP_SIM_PARAMS(SIDESTEP_SIM_ENTRY)
    SIDESTEP_MODEL_PARAMS(SIDESTEP_MODEL_ENTRY)
    SIDESTEP_OPINION_PARAMS(SIDESTEP_OPINION_ENTRY)
    SIDESTEP_AIRCRAFT_PARAMS(SIDESTEP_AIRCRAFT_ENTRY)
};

std::optional<std::size_t> index_of(std::string_view text) {
  std::size_t i = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), i);
  if (text.empty() || ec != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return i;
}

const Param* key_in(Section s, std::string_view key) {
  for (const Param& p : params_of(s))
    if (p.key == key) return &p;
  return nullptr;
}

}  // namespace

std::string_view section_name(Section s) {
  switch (s) {
    case Section::top: return "";
    case Section::sim: return "sim";
    case Section::model: return "model";
    case Section::opinion: return "opinion";
    case Section::aircraft: return "aircraft";
  }
  return "?";
}

std::span<const Param> all_params() { return kParams; }

std::span<const Param> params_of(Section s) {
  const auto first = std::find_if(std::begin(kParams), std::end(kParams),
                                  [s](const Param& p) { return p.section == s; });
  const auto last = std::find_if(first, std::end(kParams),
                                 [s](const Param& p) { return p.section != s; });
  return {first, last};
}

std::string Param::dotted(std::optional<std::size_t> aircraft) const {
  if (section == Section::top) return std::string(key);
  std::string out(section_name(section));
  out += '.';
  if (section == Section::aircraft) out.append(aircraft ? std::to_string(*aircraft) : "N") += '.';
  return out.append(key);
}

std::string ParamPath::dotted() const {
  std::string out = param->dotted(aircraft);
  if (component >= 0) out += component == 0 ? "_x" : "_y";
  return out;
}

std::optional<ParamPath> find_param(std::string_view key) {
  std::vector<std::string_view> parts;
  for (std::size_t from = 0;;) {
    const std::size_t dot = key.find('.', from);
    parts.push_back(key.substr(from, dot == std::string_view::npos ? dot : dot - from));
    if (dot == std::string_view::npos) break;
    from = dot + 1;
  }
  ParamPath path;
  Section section = Section::top;
  if (parts.size() == 3 && parts[0] == "aircraft") {
    path.aircraft = index_of(parts[1]);
    if (!path.aircraft) return std::nullopt;
    section = Section::aircraft;
  } else if (parts.size() == 2) {
    const Section named[] = {Section::sim, Section::model, Section::opinion};
    const auto it = std::find_if(std::begin(named), std::end(named),
                                 [&](Section s) { return section_name(s) == parts[0]; });
    if (it == std::end(named)) return std::nullopt;
    section = *it;
  } else if (parts.size() != 1) {
    return std::nullopt;
  }
  const std::string_view name = parts.back();
  path.param = key_in(section, name);
  if (!path.param && name.size() > 2 && (name.ends_with("_x") || name.ends_with("_y"))) {
    path.param = key_in(section, name.substr(0, name.size() - 2));
    if (!path.param || path.param->kind != Kind::point) return std::nullopt;
    path.component = name.back() == 'x' ? 0 : 1;
  }
  if (!path.param) return std::nullopt;
  return path;
}

ValueRange valid_range(const Param& p, const Scenario& s, std::size_t i) {
  constexpr double kMax = std::numeric_limits<double>::max();
  ValueRange r{-kMax, kMax};
  if (p.rule.bound == Rule::Bound::at_least) r.lo = p.rule.low;
  if (p.rule.bound == Rule::Bound::above) r.lo = std::nextafter(p.rule.low, kInf);
  r.hi = std::min(r.hi, p.rule.high);
  if (p.rule.at_most_value) r.hi = std::min(r.hi, p.rule.at_most_value(s, i));
  if (!p.rule.greater_than.empty()) {
    const ConstFieldRef other = find_param(p.rule.greater_than)->param->const_field(s, i);
    r.lo = std::max(r.lo, std::nextafter(*std::get<const double*>(other), kInf));
  }
  return r;
}

bool same_value(const Param& p, const Scenario& a, const Scenario& b, std::size_t i) {
  const ConstFieldRef y = p.const_field(b, i);
  return std::visit(
      [&](const auto& x) {
        using Ref = std::remove_cvref_t<decltype(x)>;
        const Ref& other = std::get<Ref>(y);
        if constexpr (std::is_pointer_v<Ref>) return *x == *other;
        else return x.get(x.field) == other.get(other.field);
      },
      p.const_field(a, i));
}

}  // namespace sidestep
