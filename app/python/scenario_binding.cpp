// sidestep.Aircraft, sidestep.Scenario and sidestep.load(): scenarios from files or
// built in code, every value readable and settable by its TOML key.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <set>

#include "bindings.h"
#include "core/scenario_io.h"
#include "overrides.h"
#include "scenario_keys.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace sidestep::python {

namespace {

const std::set<std::string> kAircraftKeys = {"name", "start", "target", "bias", "speed", "heading"};

std::string aircraft_key(std::size_t i, const std::string& key) {
  return "aircraft." + std::to_string(i) + "." + key;
}

template <class T>
T cast_value(const py::handle& v, const std::string& key, const char* expected) {
  try {
    return v.cast<T>();
  } catch (const py::cast_error&) {
    throw py::value_error(key + ": " + expected);
  }
}

// A dict such as {"start": (0, 0), "target": (10, 0)}, checked as the reader checks
// an [[aircraft]] table (same messages).
AircraftDef aircraft_from_dict(const py::dict& d, std::size_t i) {
  AircraftDef a;
  for (const auto& [k, v] : d) {
    const std::string key = py::str(k);
    if (!kAircraftKeys.count(key)) {
      std::string list;
      for (const std::string& allowed : kAircraftKeys) list += (list.empty() ? "" : ", ") + allowed;
      throw py::value_error(aircraft_key(i, key) + ": unknown key (expected one of: " + list + ")");
    }
  }
  for (const char* required : {"start", "target"})
    if (!d.contains(required))
      throw py::value_error(aircraft_key(i, required) + ": missing required key (expected [x, y] in m)");
  a.start = cast_value<Vec2>(d["start"], aircraft_key(i, "start"), "expected two numbers [x, y]");
  a.target = cast_value<Vec2>(d["target"], aircraft_key(i, "target"), "expected two numbers [x, y]");
  if (d.contains("name")) a.name = cast_value<std::string>(d["name"], aircraft_key(i, "name"), "expected a string");
  if (d.contains("bias")) a.bias = cast_value<double>(d["bias"], aircraft_key(i, "bias"), "expected a number");
  for (const char* opt : {"speed", "heading"})
    if (d.contains(opt) && !d[opt].is_none())
      (std::string(opt) == "speed" ? a.speed : a.heading) =
          cast_value<double>(d[opt], aircraft_key(i, opt), "expected a number");
  return a;
}

Scenario make_scenario(const py::sequence& aircraft, const std::string& name, const py::handle& set) {
  Scenario s = default_scenario();
  s.name = name;
  for (std::size_t i = 0; i < aircraft.size(); ++i) {
    const py::handle item = aircraft[i];
    AircraftDef a = py::isinstance<py::dict>(item) ? aircraft_from_dict(item.cast<py::dict>(), i)
                                                  : cast_value<AircraftDef>(item, "aircraft." + std::to_string(i),
                                                                            "expected a sidestep.Aircraft or a dict");
    if (a.name.empty()) a.name = "A" + std::to_string(i + 1);  // as the reader names them
    s.aircraft.push_back(std::move(a));
  }
  if (const std::string problem = validate_scenario(s); !problem.empty()) throw py::value_error(problem);
  return with_overrides(s, overrides_from(set));
}

py::tuple pair(const Vec2& v) { return py::make_tuple(v[0], v[1]); }

std::string repr(const AircraftDef& a) {
  std::string out = "Aircraft(start=" + py::repr(pair(a.start)).cast<std::string>() +
                    ", target=" + py::repr(pair(a.target)).cast<std::string>() +
                    ", name=" + py::repr(py::str(a.name)).cast<std::string>();
  if (a.bias != 0.0) out += ", bias=" + py::repr(py::float_(a.bias)).cast<std::string>();
  if (a.speed) out += ", speed=" + py::repr(py::float_(*a.speed)).cast<std::string>();
  if (a.heading) out += ", heading=" + py::repr(py::float_(*a.heading)).cast<std::string>();
  return out + ")";
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<AircraftDef>(m, "Aircraft", "One aircraft: start and target (m), its bias b_i, "
                                         "optional speed (m/s) and initial heading (rad).")
      .def(py::init([](Vec2 start, Vec2 target, std::string name, double bias,
                       std::optional<double> speed, std::optional<double> heading) {
             return AircraftDef{std::move(name), start, target, bias, speed, heading};
           }),
           "start"_a, "target"_a, py::kw_only(), "name"_a = "", "bias"_a = 0.0,
           "speed"_a = py::none(), "heading"_a = py::none())
      .def_property_readonly("name", [](const AircraftDef& a) { return a.name; })
      .def_property_readonly("start", [](const AircraftDef& a) { return pair(a.start); })
      .def_property_readonly("target", [](const AircraftDef& a) { return pair(a.target); })
      .def_property_readonly("bias", [](const AircraftDef& a) { return a.bias; })
      .def_property_readonly("speed", [](const AircraftDef& a) { return a.speed; })
      .def_property_readonly("heading", [](const AircraftDef& a) { return a.heading; })
      .def("__repr__", &repr);

  py::class_<Scenario>(m, "Scenario",
                       "A scenario: every value by its TOML key, as in a scenario file "
                       "(docs/scenario-format.md). s[\"opinion.damping\"] = 2.0 is checked "
                       "like --set opinion.damping=2.0 and raises ValueError naming the key.")
      .def(py::init(&make_scenario), "aircraft"_a, py::kw_only(), "name"_a = "unnamed",
           "set"_a = py::none(),
           "Aircraft (sidestep.Aircraft or dicts with the keys of an [[aircraft]] table), "
           "the defaults for everything else, then the `set` overrides {KEY: value}.")
      .def("__getitem__", &scenario_value, "key"_a)
      .def("__setitem__",
           [](Scenario& s, const std::string& key, const py::object& value) {
             s = with_overrides(s, overrides_from(py::dict(py::arg(key.c_str()) = value)));
           }, "key"_a, "value"_a)
      .def("keys", &scenario_keys, "Every key with a value (aircraft.N.KEY for each aircraft).")
      .def("copy",
           [](const Scenario& s, const py::object& set) { return with_overrides(s, overrides_from(set)); },
           py::kw_only(), "set"_a = py::none(), "A copy, with the `set` overrides applied.")
      .def("to_toml", &to_toml, "The scenario file text; sidestep.load() reads it back exactly.")
      .def_property_readonly("aircraft",
                             [](const Scenario& s) { return py::tuple(py::cast(s.aircraft)); },
                             "The aircraft (copies; set values by key: s[\"aircraft.0.bias\"] = 1).")
      .def("__repr__",
           [](const Scenario& s) {
             return "<sidestep.Scenario " + py::repr(py::str(s.name)).cast<std::string>() + ", " +
                    std::to_string(s.aircraft.size()) + " aircraft>";
           })
      .def(py::pickle([](const Scenario& s) { return to_toml(s); },
                      [](const std::string& text) {
                        ScenarioLoad load = parse_scenario(text, "a pickled Scenario");
                        if (!load.ok()) throw py::value_error(load.error);
                        return std::move(load.scenario);
                      }));

  m.def(
      "load",
      [](const std::filesystem::path& path, const py::object& set) {
        ScenarioLoad load = load_scenario_file(path.string(), overrides_from(set));
        if (!load.ok()) throw py::value_error(load.error);
        return std::move(load.scenario);
      },
      "path"_a, py::kw_only(), "set"_a = py::none(),
      "Read a scenario file; `set` {KEY: value} overrides values as --set does. Bad input "
      "raises ValueError with the command line's message (file, line, key).");
}

}  // namespace sidestep::python
