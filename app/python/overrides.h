#pragma once
// Python values as `--set KEY=VALUE` overrides, so that every key a scenario file
// has can be set from Python and is checked, with the same messages, as the command
// line checks it (core/scenario_io.h).
#include <pybind11/pybind11.h>
#include <string>
#include <vector>

#include "core/params.h"

namespace sidestep::python {

// {"opinion.damping": 2.0, "aircraft.1.start": (0, 5)} -> {"opinion.damping=2.0",
// "aircraft.1.start=[0.0, 5.0]"}, in the dict's order; None or an empty dict: none.
// Python types are kept: a str is a TOML string, a float stays a float (sim.seed = 2.0
// is refused like --set sim.seed=2.0). Throws ValueError naming the key for values
// TOML cannot spell.
std::vector<std::string> overrides_from(const pybind11::handle& set);

// s with the overrides applied and checked; throws ValueError with the reader's
// message ("--set KEY=VALUE: KEY: what was expected").
Scenario with_overrides(const Scenario& s, const std::vector<std::string>& overrides);

}  // namespace sidestep::python
