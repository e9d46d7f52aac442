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

// The rule of kMaxCoordinate (core/params.h) for coordinates outside the parameter table: [[generate]]
// crowds and a sweep's draw ranges.
inline constexpr const char* kCoordinateRule =
    "must lie within 1e6 m of the origin (the broad phase stores floats, whose rounding "
    "beyond that outgrows the sensing radius)";

// The first rule the scenario breaks, if any.
std::optional<ScenarioProblem> find_problem(const Scenario& s);
// The same without the aircraft: what the reader checks before generating a crowd.
std::optional<ScenarioProblem> find_parameter_problem(const Scenario& s);

}  // namespace sidestep
