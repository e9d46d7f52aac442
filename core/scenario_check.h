#pragma once
// Which values a scenario may hold: one list of rules for files, `--set` and the editor.
#include <optional>
#include <string>

#include "params.h"

namespace sidestep {

struct ScenarioProblem {
  std::string key;   // dotted path, e.g. "model.radius" or "aircraft.1.start"
  std::string what;  // what was expected
};

// The first rule the scenario breaks, if any.
std::optional<ScenarioProblem> find_problem(const Scenario& s);

}  // namespace sidestep
