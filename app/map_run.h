#pragma once
// Two-parameter maps (`sidestep map`): the grid of encounters, its metrics, the
// CSV and the heat-map charts. Shared by `map` and `reproduce`.
#include <ostream>
#include <string>
#include <vector>

#include "core/map_grid.h"
#include "render/chart.h"

namespace sidestep::app {

struct MapResult {
  Scenario base;                 // the scenario with the --set overrides
  GridAxis x, y;
  std::vector<RunRecord> cells;  // row-major: cell (ix, iy) at iy * x.count + ix
};

// Throws UsageError on a bad file, key or value (naming it).
MapResult compute_map(const std::string& scenario_path, const GridAxis& x, const GridAxis& y,
                      const std::vector<std::string>& overrides, int threads);

// The metrics a map can show.
inline const std::vector<std::string> kMapMetrics = {
    "blocking", "opinion_blocking", "saving", "min_separation", "min_separation_filter"};

// One value per cell (NaN where undefined); the metric must be in kMapMetrics.
std::vector<double> metric_values(const MapResult& m, const std::string& metric);

// An axis title: "A2 target x (m)" for aircraft.1.target_x (by the aircraft's
// name in s), else the key itself.
std::string axis_label(const Scenario& s, const std::string& key);

chart::HeatMap map_chart(const MapResult& m, const std::string& metric);

void write_map_csv(std::ostream& out, const MapResult& m);

}  // namespace sidestep::app
