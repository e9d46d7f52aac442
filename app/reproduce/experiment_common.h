#pragma once
// What the experiments share: where the scenarios are, loading them, and the few
// measures read off a run's summary.
#include <filesystem>
#include <string>
#include <vector>

#include "core/map_grid.h"
#include "core/sweep_spec.h"
#include "results.h"

namespace sidestep::app::repro {

struct Inputs {
  std::filesystem::path scenarios;  // the folder of the shipped scenario files
  int threads = 1;
  bool quick = false;               // fewer seeds and coarser maps
};

// Throw UsageError naming the file on a bad or missing scenario.
Scenario load_scenario(const Inputs& in, const std::string& file,
                       const std::vector<std::string>& overrides = {});
SweepSpec load_spec(const Inputs& in, const std::string& file);

// A map axis "KEY=FROM:TO:COUNT"; throws UsageError with parse_grid_axis's message.
GridAxis grid_axis(const std::string& text);

Scenario with_opinion(Scenario s, bool on);

// s, time of arrival of aircraft i; NaN if it never arrived.
double flight(const Summary& s, std::size_t i);
// s, the longest time any aircraft spent in blocking mode.
double longest_blocking(const Summary& s);
// Fraction of aircraft i's filter-only flight time that opinions save (core/sweep.h).
double saving(const Summary& filter_only, const Summary& with_opinions, std::size_t i);
// The largest-magnitude value of aircraft i's series (its sign kept); 0 if none.
double peak(const std::vector<std::vector<double>>& series, std::size_t i);
// s, the first sample at which aircraft i's opinion is nonzero; NaN if never.
double opinion_from(const Trace& t, std::size_t i);

}  // namespace sidestep::app::repro
