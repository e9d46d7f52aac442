#include "overrides.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/scenario_io.h"

namespace py = pybind11;

namespace sidestep::python {

namespace {

// Shortest text that reads back as the same double, and reads as a TOML float.
std::string float_literal(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  std::string s(buf, end);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string string_literal(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\', out += c;
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += buf;
    } else out += c;
  }
  return out + "\"";
}

std::string toml_literal(const py::handle& v, const std::string& key) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(v)) return string_literal(v.cast<std::string>());
  if (py::isinstance<py::float_>(v)) return float_literal(v.cast<double>());
  if (py::isinstance<py::int_>(v)) return py::str(v);
  if (py::isinstance<py::sequence>(v)) {  // also numpy arrays
    std::string out = "[";
    for (const py::handle item : py::iter(v)) {
      if (out.size() > 1) out += ", ";
      out += toml_literal(item, key);
    }
    return out + "]";
  }
  // numpy's scalars: integers have __index__, floating types __float__.
  if (py::hasattr(v, "__index__")) return py::str(py::module_::import("operator").attr("index")(v));
  if (py::hasattr(v, "__float__")) return float_literal(py::float_(py::reinterpret_borrow<py::object>(v)));
  throw py::value_error(key + ": cannot use a " +
                        py::str(py::type::of(v).attr("__name__")).cast<std::string>() +
                        " as a value (give a number, bool, str or a list of numbers)");
}

}  // namespace

std::vector<std::string> overrides_from(const py::handle& set) {
  std::vector<std::string> out;
  if (set.is_none()) return out;
  if (!py::isinstance<py::dict>(set))
    throw py::type_error("set: expected a dict {\"SECTION.KEY\": value}");
  for (const auto& [k, v] : set.cast<py::dict>()) {
    if (!py::isinstance<py::str>(k)) throw py::type_error("set: keys are strings such as \"opinion.damping\"");
    const std::string key = k.cast<std::string>();
    if (v.is_none()) throw py::value_error(key + ": None is not a value");
    out.push_back(key + "=" + toml_literal(v, key));
  }
  return out;
}

Scenario with_overrides(const Scenario& s, const std::vector<std::string>& overrides) {
  if (overrides.empty()) return s;
  ScenarioLoad load = parse_scenario(to_toml(s), "Scenario.to_toml()", overrides);
  if (!load.ok()) throw py::value_error(load.error);
  return std::move(load.scenario);
}

}  // namespace sidestep::python
