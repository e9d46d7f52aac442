#pragma once
// Trajectories and opinions of a run, recorded and drawn as line charts (the
// report's figures; the GL renderer draws the animated ones).
#include <string>
#include <vector>

#include "core/run.h"
#include "render/chart.h"

namespace sidestep::app {

struct Trace {
  std::vector<double> t;                  // s
  std::vector<std::vector<double>> x, y;  // m, per aircraft
  std::vector<std::vector<double>> z;     // opinion steering each aircraft; NaN once arrived
  std::vector<std::vector<double>> u;     // 1/s, its largest attention; NaN once arrived
  std::vector<std::vector<Mode>> mode;    // Def. 1; the last sample repeats the one before
  Summary summary;
};

// Runs s, keeping every `every`-th step (and the last).
Trace record_trace(const Scenario& s, int every = 5);

// Paths of one or two runs of the same scenario: the filter-only run dashed, the
// opinion-guided run solid; starts as circles, targets as squares; one metre as
// long on both axes, the legend outside the frame.
chart::LineChart trajectory_chart(const Scenario& s, const std::string& title,
                                  const Trace* filter_only, const Trace* with_opinion);

// z_i(t) of each aircraft in one run.
chart::LineChart opinion_chart(const Scenario& s, const std::string& title, const Trace& trace);

}  // namespace sidestep::app
