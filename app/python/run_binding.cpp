// sidestep.run(): one run, its summary as `sidestep run --json` writes it, and its
// trace as numpy arrays (rows = recorded steps, columns = aircraft).
#include <pybind11/stl.h>

#include <algorithm>

#include "bindings.h"
#include "core/run.h"
#include "json_to_python.h"
#include "numpy_buffer.h"
#include "core/summary_json.h"
#include "trace.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace sidestep::python {

namespace {

struct PyRunResult {
  py::dict summary;
  py::object t, x, y, heading, desired, nominal, safe, opinion, attention, mode;
};

PyRunResult run_result(const Summary& summary, Trace&& trace) {
  PyRunResult r;
  r.summary = to_python(outputs::summary_json(summary)).cast<py::dict>();
  const auto rows = static_cast<py::ssize_t>(trace.rows());
  const auto n = static_cast<py::ssize_t>(trace.aircraft);
  r.t = as_numpy(std::move(trace.t), {rows});
  r.x = as_numpy(std::move(trace.x), {rows, n});
  r.y = as_numpy(std::move(trace.y), {rows, n});
  r.heading = as_numpy(std::move(trace.heading), {rows, n});
  r.desired = as_numpy(std::move(trace.desired), {rows, n});
  r.nominal = as_numpy(std::move(trace.nominal), {rows, n});
  r.safe = as_numpy(std::move(trace.safe), {rows, n});
  r.opinion = as_numpy(std::move(trace.opinion), {rows, n});
  r.attention = as_numpy(std::move(trace.attention), {rows, n});
  r.mode = as_numpy(std::move(trace.mode), {rows, n});
  return r;
}

PyRunResult run_scenario(const Scenario& scenario, bool opinion, std::optional<long long> seed,
                         int record_every, int threads) {
  if (record_every < 0) throw py::value_error("record_every: must be at least 0 (0: no trace)");
  if (threads < 1 || threads > 256) throw py::value_error("threads: must be from 1 to 256");
  Scenario s = scenario;
  s.opinion.enabled = opinion;
  if (seed) {
    if (*seed < 0) throw py::value_error("sim.seed: expected a non-negative integer");
    s.sim.seed = static_cast<unsigned long long>(*seed);
  }
  TraceRecorder recorder(s.aircraft.size(), std::max(record_every, 1));
  Summary summary;
  {
    py::gil_scoped_release free_python;  // other Python threads run meanwhile
    StepObserver observer;
    if (record_every > 0)
      observer = [&](const State& before, const StepOutput& o) { recorder.observe(before, o); };
    const StepWanted wanted = [&](std::int64_t step, double) { return recorder.wants(step); };
    summary = run(s, observer, threads, {}, wanted).summary;
  }
  return run_result(summary, std::move(recorder.trace()));
}

}  // namespace

void bind_run(py::module_& m) {
  py::tuple modes(4);
  for (int k = 0; k < 4; ++k) modes[static_cast<std::size_t>(k)] = mode_name(static_cast<Mode>(k));
  m.attr("MODES") = modes;

  py::class_<PyRunResult>(m, "RunResult",
                          "A run: `summary` is the dict `sidestep run --json` writes; the trace "
                          "arrays have one row per recorded step (the state before it and the "
                          "commands decided from it, as `run --csv`) and one column per aircraft.")
      .def_readonly("summary", &PyRunResult::summary)
      .def_readonly("t", &PyRunResult::t, "s, shape (rows,)")
      .def_readonly("x", &PyRunResult::x, "m")
      .def_readonly("y", &PyRunResult::y, "m")
      .def_readonly("heading", &PyRunResult::heading, "rad, flown")
      .def_readonly("desired", &PyRunResult::desired, "rad, towards the target")
      .def_readonly("nominal", &PyRunResult::nominal, "rad, opinion-guided")
      .def_readonly("safe", &PyRunResult::safe, "rad, the safety filter's output")
      .def_readonly("opinion", &PyRunResult::opinion, "z steering the nominal heading")
      .def_readonly("attention", &PyRunResult::attention, "1/s, the largest over the aircraft's pairs")
      .def_readonly("mode", &PyRunResult::mode, "uint8 index into sidestep.MODES")
      .def("__repr__", [](const PyRunResult& r) {
        return "<sidestep.RunResult " + py::repr(r.summary["scenario"]).cast<std::string>() + ", " +
               std::to_string(py::len(r.t)) + " rows>";
      });

  m.def("run", &run_scenario, "scenario"_a, "opinion"_a = true, "seed"_a = py::none(),
        "record_every"_a = 1, "threads"_a = 1,
        "Fly the scenario (opinions on or off; seed overrides sim.seed) until everyone "
        "arrives or sim.duration is over. record_every: keep every k-th step in the trace "
        "(0: no trace). threads: step on that many threads (the result is the same). The "
        "GIL is released while it runs.");
}

}  // namespace sidestep::python
