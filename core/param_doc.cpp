#include "param_doc.h"

#include <algorithm>
#include <initializer_list>
#include <sstream>
#include <type_traits>
#include <variant>
#include <vector>

#include "param_table.h"
#include "printed.h"

namespace sidestep {

namespace {

// Joins pieces ("[" + text would trip GCC 12's false -Wrestrict warning).
std::string cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view part : parts) out.append(part);
  return out;
}

std::string quoted_names(const Param& p, std::string_view separator) {
  std::string out;
  for (std::string_view name : p.rule.choices)
    out.append(out.empty() ? "" : separator).append("\"").append(name).append("\"");
  return out;
}

// What the file spells: the unit, or the kind of a value without one.
std::string unit_of(const Param& p) {
  switch (p.kind) {
    case Kind::point: return cat({"[", p.unit, ", ", p.unit, "]"});
    case Kind::integer: return "integer";
    case Kind::flag: return "bool";
    case Kind::text: return "text";
    case Kind::choice: return "text";
    default: return std::string(p.unit);
  }
}

std::string default_of(const Param& p) {
  if (!p.rule.absent_text.empty()) return std::string(p.rule.absent_text);
  if (p.rule.is_required) return "required";
  const Scenario s = [] {
    Scenario d = default_scenario();
    d.aircraft.push_back(AircraftDef{});
    return d;
  }();
  return std::visit(
      [&](const auto& field) -> std::string {
        using Field = std::remove_cvref_t<decltype(field)>;
        if constexpr (std::is_same_v<Field, const double*>) return shortest(*field);
        else if constexpr (std::is_same_v<Field, const unsigned long long*>) return std::to_string(*field);
        else if constexpr (std::is_same_v<Field, const bool*>) return *field ? "true" : "false";
        else if constexpr (std::is_same_v<Field, const std::string*>) return cat({"\"", *field, "\""});
        else if constexpr (std::is_same_v<Field, const Vec2*>)
          return cat({"[", shortest((*field)[0]), ", ", shortest((*field)[1]), "]"});
        else if constexpr (std::is_same_v<Field, ChoiceRefT<true>>)
          return cat({"\"", p.rule.choices[static_cast<std::size_t>(field.get(field.field))], "\""});
        else return "";  // an optional value has absent_text
      },
      p.const_field(s, 0));
}

std::string rule_of(const Param& p, bool markdown) {
  const std::string_view code = markdown ? "`" : "";
  std::string out;
  if (p.kind == Kind::choice) return quoted_names(p, markdown ? " \\| " : " | ");
  if (p.kind != Kind::number && p.kind != Kind::optional_number && p.kind != Kind::point &&
      p.kind != Kind::integer)
    return out;
  switch (p.rule.bound) {
    case Rule::Bound::none: out = "finite"; break;
    case Rule::Bound::above: out = cat({"> ", shortest(p.rule.low)}); break;
    case Rule::Bound::at_least: out = cat({">= ", shortest(p.rule.low)}); break;
  }
  if (p.rule.high < kInf) out = cat({shortest(p.rule.low), " to ", shortest(p.rule.high)});
  if (!p.rule.greater_than.empty()) out += cat({", > ", code, p.rule.greater_than, code});
  if (!p.rule.at_most_text.empty()) out += cat({", <= ", code, p.rule.at_most_text, code});
  if (p.rule.inf_ok) out += cat({" or ", code, "inf", code});
  return out;
}

// A markdown table cell: a | would end it.
std::string table_cell(std::string_view text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string key_of(const Param& p, bool markdown) {
  const std::string_view code = markdown ? "`" : "";
  if (p.section == Section::aircraft) return cat({"[[aircraft]] ", code, p.key, code});
  return cat({code, p.dotted(), code});
}

}  // namespace

std::string params_markdown() {
  std::ostringstream o;
  o << "| key | unit | default | rule | meaning |\n| --- | --- | --- | --- | --- |\n";
  for (const Param& p : all_params())
    o << "| " << key_of(p, true) << " | " << unit_of(p) << " | " << default_of(p) << " | "
      << rule_of(p, true) << " | " << table_cell(p.help)
      << (p.rule.is_restarting ? "; a change restarts the editor's run" : "") << " |\n";
  return o.str();
}

std::string params_listing() {
  std::vector<std::vector<std::string>> rows;
  for (const Param& p : all_params())
    rows.push_back({key_of(p, false), unit_of(p), default_of(p), rule_of(p, false), std::string(p.help)});
  std::size_t width[4] = {0, 0, 0, 0};
  for (const auto& r : rows)
    for (std::size_t c = 0; c < 4; ++c) width[c] = std::max(width[c], r[c].size());
  std::string out;
  for (const auto& r : rows) {
    for (std::size_t c = 0; c < 4; ++c) out += r[c] + std::string(width[c] - r[c].size() + 2, ' ');
    out += r[4] + "\n";
  }
  return out;
}

std::optional<std::string> generated_part(const std::string& doc) {
  const std::size_t begin = doc.find(kGeneratedBegin);
  if (begin == std::string::npos) return std::nullopt;
  const std::size_t from = doc.find('\n', begin);
  const std::size_t end = doc.find(kGeneratedEnd, begin);
  if (from == std::string::npos || end == std::string::npos || end < from) return std::nullopt;
  return doc.substr(from + 1, end - from - 1);
}

std::optional<std::string> with_generated_part(const std::string& doc, const std::string& table) {
  if (!generated_part(doc)) return std::nullopt;
  const std::size_t from = doc.find('\n', doc.find(kGeneratedBegin)) + 1;
  const std::size_t end = doc.find(kGeneratedEnd, from);
  return doc.substr(0, from) + table + doc.substr(end);
}

}  // namespace sidestep
