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

// Finite but absurd values are refused with the rule stated (docs/scenario-format.md).
inline constexpr double kMinDt = 1e-6;         // s, smallest sim.dt
inline constexpr double kMaxSteps = 1e12;      // largest sim.duration / sim.dt
inline constexpr double kMaxCoordinate = 1e6;  // m, largest |x| or |y| of a start or target
inline constexpr const char* kCoordinateRule =
    "must lie within 1e6 m of the origin (the broad phase stores floats, whose rounding "
    "beyond that outgrows the sensing radius)";

// The first rule the scenario breaks, if any.
std::optional<ScenarioProblem> find_problem(const Scenario& s);
// The same without the aircraft: what the reader checks before generating a crowd.
std::optional<ScenarioProblem> find_parameter_problem(const Scenario& s);

}  // namespace sidestep
