// sidestep.sweep() and sidestep.bifurcation(): the Monte Carlo sweep and the
// bifurcation diagram, their summaries equal to what the commands write with --json.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "bindings.h"
#include "core/opinion.h"
#include "core/sweep_csv.h"
#include "core/sweep_spec.h"
#include "core/work_limits.h"
#include "json_to_python.h"
#include "numpy_buffer.h"
#include "core/bifurcation_json.h"
#include "core/sweep_json.h"
#include "overrides.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace sidestep::python {

namespace {

struct PySweepResult {
  py::dict summary;
  py::dict records;
};

// The per-run records as columns (the names of the sweep CSV, docs/sweep-format.md,
// without the aircraft prefix: per-aircraft columns have one column per aircraft).
py::dict record_columns(const std::vector<RunRecord>& records, std::size_t aircraft) {
  const auto rows = static_cast<py::ssize_t>(records.size());
  const auto n = static_cast<py::ssize_t>(aircraft);
  std::vector<std::int64_t> run, violations_filter, violations_opinion;
  std::vector<std::uint64_t> sweep_seed, seed;
  std::vector<double> min_sep_filter, min_sep_opinion;
  std::vector<std::uint8_t> blocked_f, blocked_o;
  std::vector<double> start_x, start_y, target_x, target_y, flight_filter, flight_opinion,
      blocking_filter, blocking_opinion, saved;
  for (const RunRecord& r : records) {
    run.push_back(r.run), sweep_seed.push_back(r.sweep_seed), seed.push_back(r.seed);
    min_sep_filter.push_back(r.min_sep_filter), min_sep_opinion.push_back(r.min_sep_opinion);
    violations_filter.push_back(r.violations_filter), violations_opinion.push_back(r.violations_opinion);
    blocked_f.push_back(blocked_filter(r)), blocked_o.push_back(blocked_opinion(r));
    for (const AircraftOutcome& a : r.aircraft) {
      start_x.push_back(a.start[0]), start_y.push_back(a.start[1]);
      target_x.push_back(a.target[0]), target_y.push_back(a.target[1]);
      flight_filter.push_back(a.flight_filter), flight_opinion.push_back(a.flight_opinion);
      blocking_filter.push_back(a.blocking_filter), blocking_opinion.push_back(a.blocking_opinion);
      saved.push_back(saving(a));
    }
  }
  py::dict out;
  out["run"] = as_numpy(std::move(run), {rows});
  out["sweep_seed"] = as_numpy(std::move(sweep_seed), {rows});
  out["seed"] = as_numpy(std::move(seed), {rows});
  out["start_x"] = as_numpy(std::move(start_x), {rows, n});
  out["start_y"] = as_numpy(std::move(start_y), {rows, n});
  out["target_x"] = as_numpy(std::move(target_x), {rows, n});
  out["target_y"] = as_numpy(std::move(target_y), {rows, n});
  out["flight_filter"] = as_numpy(std::move(flight_filter), {rows, n});
  out["flight_opinion"] = as_numpy(std::move(flight_opinion), {rows, n});
  out["blocking_filter"] = as_numpy(std::move(blocking_filter), {rows, n});
  out["blocking_opinion"] = as_numpy(std::move(blocking_opinion), {rows, n});
  out["saving"] = as_numpy(std::move(saved), {rows, n});
  out["min_sep_filter"] = as_numpy(std::move(min_sep_filter), {rows});
  out["min_sep_opinion"] = as_numpy(std::move(min_sep_opinion), {rows});
  out["violations_filter"] = as_numpy(std::move(violations_filter), {rows});
  out["violations_opinion"] = as_numpy(std::move(violations_opinion), {rows});
  out["blocked_filter"] = as_numpy(std::move(blocked_f), {rows}).attr("view")("bool");
  out["blocked_opinion"] = as_numpy(std::move(blocked_o), {rows}).attr("view")("bool");
  return out;
}

PySweepResult sweep(const std::filesystem::path& path, std::optional<int> threads,
                    std::optional<long long> runs, std::optional<long long> seed,
                    std::optional<std::pair<int, int>> shard, const py::object& set) {
  SweepSpecLoad load = load_sweep_spec(path.string(), overrides_from(set));
  if (!load.ok()) throw py::value_error(load.error);
  SweepSpec& spec = load.spec;
  if (runs) {
    if (*runs < 1) throw py::value_error("runs: must be at least 1");
    spec.runs = *runs;
  }
  if (seed) {
    if (*seed < 0) throw py::value_error("seed: expected a non-negative integer");
    spec.seed = static_cast<unsigned long long>(*seed);
  }
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int workers = threads.value_or(cores);
  if (workers < 1 || workers > 256) throw py::value_error("threads: must be from 1 to 256");
  const auto [k, n] = shard.value_or(std::pair{1, 1});
  if (n < 1 || k < 1 || k > n || n > kMaxShards)
    throw py::value_error("shard: expected (K, N) with 1 <= K <= N <= " + std::to_string(kMaxShards));
  const RunBlock block = shard_block(spec.runs, k, n);
  // The command line's default limits (docs/reliability.md): no --max-work here.
  if (const std::string e = sweep_block_over_limit(spec.base, block.last - block.first, WorkLimits{});
      !e.empty())
    throw py::value_error("runs=" + std::to_string(spec.runs) + ": " + e);
  std::vector<RunRecord> records;
  SweepSummary summary;
  std::string bad_draw;
  {
    py::gil_scoped_release free_python;
    try {
      records = run_sweep(spec, block.first, block.last, workers);
    } catch (const std::runtime_error& e) {  // a draw that is no valid scenario
      bad_draw = e.what();
    }
    summary = summarise(records);
  }
  if (!bad_draw.empty()) throw py::value_error(path.string() + ": " + bad_draw);
  return {to_python(outputs::sweep_shard_json(summary, spec, k, n)).cast<py::dict>(),
          record_columns(records, spec.base.aircraft.size())};
}

py::dict bifurcation(const py::object& set, std::optional<double> u_max, int steps) {
  std::vector<std::string> sets = overrides_from(set);
  std::string error;
  const OpinionParams p = outputs::bifurcation_params(sets, error);
  if (!error.empty()) throw py::value_error(error);
  const double u_high = u_max.value_or(3.0 * critical_attention(p));
  if (!(u_high >= 1e-9) || !std::isfinite(u_high)) throw py::value_error("u_max: must be a finite number of at least 1e-9");
  if (steps < 2) throw py::value_error("steps: must be at least 2");
  BifurcationDiagram d;
  {
    py::gil_scoped_release free_python;
    d = bifurcation_diagram(p, 0.0, u_high, steps);
  }
  return to_python(outputs::bifurcation_json(p, d, 0.0, u_high)).cast<py::dict>();
}

}  // namespace

void bind_studies(py::module_& m) {
  py::class_<PySweepResult>(m, "SweepResult",
                            "A sweep: `summary` is the dict `sidestep sweep --json` writes; "
                            "`records` the per-run columns of its --csv as numpy arrays "
                            "(per-aircraft columns have shape (runs, aircraft)).")
      .def_readonly("summary", &PySweepResult::summary)
      .def_readonly("records", &PySweepResult::records)
      .def("__repr__", [](const PySweepResult& r) {
        return "<sidestep.SweepResult " + py::repr(r.summary["runs"]).cast<std::string>() + " runs>";
      });

  m.def("sweep", &sweep, "spec"_a, py::kw_only(), "threads"_a = py::none(), "runs"_a = py::none(),
        "seed"_a = py::none(), "shard"_a = py::none(), "set"_a = py::none(),
        "Monte Carlo encounters of a sweep spec (docs/sweep-format.md), each flown filter-only "
        "and with opinions, as `sidestep sweep`: threads (default: the cores), runs and seed "
        "override the spec, shard=(K, N) flies block K of N, set {KEY: value} overrides "
        "scenario values. The GIL is released while it runs.");
  m.def("bifurcation", &bifurcation, py::kw_only(), "set"_a = py::none(), "u_max"_a = py::none(),
        "steps"_a = 300,
        "Equilibria of the two-agent opinion dynamics against shared attention u, as "
        "`sidestep bifurcation --json` writes them: set {\"opinion.KEY\": value} for damping, "
        "self_weight, other_weight; u_max in 1/s (default 3 u*); steps intervals of u.");
}

}  // namespace sidestep::python
