#pragma once
// A sweep spec: a scenario file with a [sweep] table that says how each Monte Carlo
// run draws its encounter (docs/sweep-format.md). Starts and targets not named in
// [sweep] stay as the file gives them.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "params.h"
#include "work_limits.h"

namespace sidestep {

struct UniformRange {
  double low = 0.0, high = 0.0;  // m, drawn uniformly in [low, high]
};

// Which coordinates of one aircraft a run draws; unset ones keep the file's value.
struct AircraftDraw {
  int id = 0;  // index into Scenario::aircraft
  std::optional<UniformRange> start_x, start_y, target_x, target_y;
};

struct SweepSpec {
  Scenario base;                   // the scenario as the file gives it
  unsigned long long seed = 1;     // sweep seed: every run's draws and noise derive from it
  std::int64_t runs = 200;         // default number of runs (--runs overrides)
  std::vector<AircraftDraw> draws;
};

struct SweepSpecLoad {
  SweepSpec spec;
  std::string error;  // "FILE:LINE: KEY: what"; empty on success
  bool ok() const { return error.empty(); }
};

// overrides apply as for `sidestep run --set`; sweep.KEY=VALUE ones to [sweep].
// max_work: aircraft-steps one flight may take (parse_scenario).
SweepSpecLoad load_sweep_spec(const std::string& path,
                              const std::vector<std::string>& overrides = {},
                              double max_work = kDefaultMaxWork);
SweepSpecLoad parse_sweep_spec(const std::string& text, const std::string& source_name,
                               const std::vector<std::string>& overrides = {},
                               double max_work = kDefaultMaxWork);

}  // namespace sidestep
