#include "scenario_keys.h"

#include <charconv>
#include <sstream>
#include <toml++/toml.h>

#include "core/scenario_io.h"

namespace py = pybind11;

namespace sidestep::python {

namespace {

py::object to_python(const toml::node& n) {
  if (const auto* v = n.as_floating_point()) return py::float_(v->get());
  if (const auto* v = n.as_integer()) return py::int_(v->get());
  if (const auto* v = n.as_boolean()) return py::bool_(v->get());
  if (const auto* v = n.as_string()) return py::str(v->get());
  if (const auto* a = n.as_array()) {
    py::list out;
    for (const toml::node& e : *a) out.append(to_python(e));
    return py::tuple(out);
  }
  py::dict out;
  for (const auto& [k, v] : *n.as_table()) out[py::str(std::string(k.str()))] = to_python(v);
  return out;
}

std::vector<std::string> split(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  return parts;
}

// aircraft.N: an index into an array of tables.
const toml::node* element(const toml::array& a, const std::string& part) {
  std::size_t i = 0;
  const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), i);
  if (ec != std::errc{} || end != part.data() + part.size() || i >= a.size()) return nullptr;
  return a.get(i);
}

void collect(const toml::table& t, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix + std::string(k.str());
    if (const auto* sub = v.as_table()) collect(*sub, key + ".", out);
    else if (const auto* a = v.as_array(); a && a->is_array_of_tables())
      for (std::size_t i = 0; i < a->size(); ++i)
        collect(*a->get(i)->as_table(), key + "." + std::to_string(i) + ".", out);
    else out.push_back(key);
  }
}

toml::table parsed(const Scenario& s) {
  const std::string text = to_toml(s);
  return toml::parse(std::string_view(text), std::string_view("Scenario.to_toml()"));
}

}  // namespace

py::object scenario_value(const Scenario& s, const std::string& key) {
  const toml::table root = parsed(s);
  const std::vector<std::string> parts = split(key);
  const toml::node* n = &root;
  for (const std::string& part : parts) {
    if (const auto* t = n->as_table()) n = t->get(part);
    else if (const auto* a = n->as_array(); a && a->is_array_of_tables()) n = element(*a, part);
    else n = nullptr;
    if (!n) break;
  }
  if (n && !parts.empty()) return to_python(*n);
  // An aircraft's optional values are left out of the file when unset.
  if (parts.size() == 3 && parts[0] == "aircraft" && (parts[2] == "speed" || parts[2] == "heading") &&
      root["aircraft"].as_array() && element(*root["aircraft"].as_array(), parts[1]))
    return py::none();
  throw py::key_error(key + ": no such key (Scenario.keys() lists them; docs/scenario-format.md)");
}

std::vector<std::string> scenario_keys(const Scenario& s) {
  const toml::table root = parsed(s);
  std::vector<std::string> out;
  collect(root, "", out);
  return out;
}

}  // namespace sidestep::python
