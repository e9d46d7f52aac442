// Scenario -> TOML (every key of the parameter table, units and meaning as comments)
// and atomic file writes.
#include <sstream>

#include "atomic_file.h"
#include "param_io.h"
#include "param_table.h"
#include "scenario_io.h"

namespace sidestep {

namespace {

// "key = value  # unit, help" for every key of a section that has a value.
void write_section(std::ostream& o, Section section, const Scenario& s, std::size_t i = 0) {
  for (const Param& p : params_of(section)) {
    const std::optional<std::string> value = toml_value(p, p.const_field(s, i));
    if (!value) continue;  // an absent optional value
    o << p.key << " = " << *value << "  # ";
    if (!p.unit.empty() && p.unit != "-") o << p.unit << ", ";
    o << p.help << "\n";
  }
}

}  // namespace

std::string to_toml(const Scenario& s) {
  std::ostringstream o;
  write_section(o, Section::top, s);
  for (Section section : {Section::sim, Section::model, Section::opinion}) {
    o << "\n[" << section_name(section) << "]\n";
    write_section(o, section, s);
  }
  for (std::size_t i = 0; i < s.aircraft.size(); ++i) {
    o << "\n[[aircraft]]\n";
    write_section(o, Section::aircraft, s, i);
  }
  return o.str();
}

std::string write_file_atomically(const std::string& path, std::string_view text) {
  AtomicFile file(path);
  if (!file.ok()) return path + ": cannot write the output file";
  file.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  return file.commit();
}

}  // namespace sidestep
