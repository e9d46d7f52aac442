// sidestep.inspect(): one aircraft step by step, the rows of `sidestep inspect --json`.
#include <pybind11/stl.h>

#include <cmath>
#include <optional>

#include "bindings.h"
#include "core/inspect.h"
#include "core/run.h"
#include "json_to_python.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace sidestep::python {

namespace {

py::list inspect_aircraft(const Scenario& scenario, std::optional<int> aircraft, double time,
                          double duration, long every, bool longest, bool opinion) {
  Scenario s = scenario;
  s.opinion.enabled = opinion;
  const int n = static_cast<int>(s.aircraft.size());
  if (aircraft && (*aircraft < 0 || *aircraft >= n))
    throw py::value_error("aircraft: the scenario has " + std::to_string(n) + " aircraft (0-based)");
  if (!longest && !aircraft) throw py::value_error("aircraft: give one, or longest=True");
  if (!(time >= 0.0 && std::isfinite(time))) throw py::value_error("time: must be a finite number of at least 0 s");
  if (!(duration >= 0.0 && std::isfinite(duration)))
    throw py::value_error("duration: must be a finite number of at least 0 s");
  if (every < 1) throw py::value_error("every: must be at least 1");
  std::vector<AircraftView> views;
  {
    py::gil_scoped_release free_python;
    std::optional<InspectWindow> window = InspectWindow{aircraft.value_or(0), time, time + duration, every};
    if (longest) window = longest_spell_window(s, run(s).summary, aircraft.value_or(-1), every);
    if (window) views = inspect_window(s, *window);
  }
  py::list rows;
  for (const AircraftView& v : views) rows.append(to_python(aircraft_view_json(v)));
  return rows;
}

}  // namespace

void bind_inspect(py::module_& m) {
  m.def("inspect", &inspect_aircraft, "scenario"_a, "aircraft"_a = py::none(), py::kw_only(),
        "time"_a = 0.0, "duration"_a = 0.1, "every"_a = 1, "longest"_a = false, "opinion"_a = true,
        "What one aircraft saw and decided, step by step, as `sidestep inspect`: a list of the "
        "dicts its --json rows hold (mode, headings, free headings, and per neighbour the arc, "
        "beta_dot, whether the pair blocks, z, zhat, u). aircraft: its index; time, duration: "
        "the window (s); longest: the longest blocking spell instead (of `aircraft` if given), "
        "framed by a step on each side; empty if none. The GIL is released while it flies.");
}

}  // namespace sidestep::python
