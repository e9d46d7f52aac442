#include "param_io.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <type_traits>
#include <variant>

namespace sidestep {

namespace {

// Shortest text that reads back as the same double; TOML spells infinity `inf`.
std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (std::isnan(v)) return "nan";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";  // keep it a float
  return s;
}

std::string quoted(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (c == '\n') out += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else out += c;
  }
  return out + "\"";
}

}  // namespace

// Not value<double>(): toml++ refuses an integer that a double cannot hold exactly
// (9007199254740993); this rounds it to the nearest double.
double number_of(const toml::node& n) {
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  return n.as_floating_point()->get();
}

std::string choice_list(std::span<const std::string_view> names) {
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k)
    out.append(k == 0 ? "" : k + 1 == names.size() ? " or " : ", ")
        .append("\"").append(names[k]).append("\"");
  return out;
}

std::string read_value(const toml::node& n, FieldRef field,
                       std::span<const std::string_view> choices) {
  return std::visit(
      [&](auto f) -> std::string {
        using Field = decltype(f);
        if constexpr (std::is_same_v<Field, double*> || std::is_same_v<Field, std::optional<double>*>) {
          if (!n.is_number()) return "expected a number";
          *f = number_of(n);
        } else if constexpr (std::is_same_v<Field, unsigned long long*>) {
          if (!n.is_integer() || n.value<std::int64_t>().value() < 0)
            return "expected a non-negative integer";
          *f = static_cast<unsigned long long>(n.value<std::int64_t>().value());
        } else if constexpr (std::is_same_v<Field, bool*>) {
          if (!n.is_boolean()) return "expected true or false";
          *f = n.value<bool>().value();
        } else if constexpr (std::is_same_v<Field, std::string*>) {
          if (!n.is_string()) return "expected a string";
          *f = n.value<std::string>().value();
        } else if constexpr (std::is_same_v<Field, Vec2*>) {
          const toml::array* a = n.as_array();
          if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
            return "expected two numbers [x, y]";
          *f = {number_of((*a)[0]), number_of((*a)[1])};
        } else {
          const std::optional<std::string> name = n.value<std::string>();
          for (std::size_t k = 0; name && k < choices.size(); ++k)
            if (*name == choices[k]) return f.set(f.field, static_cast<int>(k)), "";
          return "expected " + choice_list(choices);
        }
        return "";
      },
      field);
}

std::optional<std::string> toml_value(const Param& p, ConstFieldRef field) {
  return std::visit(
      [&](const auto& f) -> std::optional<std::string> {
        using Field = std::remove_cvref_t<decltype(f)>;
        if constexpr (std::is_same_v<Field, const double*>) return num(*f);
        else if constexpr (std::is_same_v<Field, const std::optional<double>*>) {
          if (!*f) return std::nullopt;
          return num(**f);
        } else if constexpr (std::is_same_v<Field, const unsigned long long*>) return std::to_string(*f);
        else if constexpr (std::is_same_v<Field, const bool*>) return *f ? "true" : "false";
        else if constexpr (std::is_same_v<Field, const std::string*>) return quoted(*f);
        else if constexpr (std::is_same_v<Field, const Vec2*>)
          return std::string("[").append(num((*f)[0])).append(", ").append(num((*f)[1])).append("]");
        else return quoted(p.rule.choices[static_cast<std::size_t>(f.get(f.field))]);
      },
      field);
}

}  // namespace sidestep
