#pragma once
// Reading a scenario's values by their TOML keys ("opinion.damping",
// "aircraft.1.start"), through the file format itself: whatever key to_toml writes
// can be read, so the module follows the format without a list of its own.
#include <pybind11/pybind11.h>
#include <string>
#include <vector>

#include "core/params.h"

namespace sidestep::python {

// The value (float, int, bool, str; a tuple for [x, y]; a dict for a table such as
// "sim"). An aircraft's unset speed or heading is None. Throws KeyError for a key the
// format does not have.
pybind11::object scenario_value(const Scenario& s, const std::string& key);

// Every key with a value: sections and their keys sorted, aircraft by index.
std::vector<std::string> scenario_keys(const Scenario& s);

}  // namespace sidestep::python
