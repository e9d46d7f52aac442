#pragma once
// The bifurcation diagram as JSON and as a chart.
#include <nlohmann/json.hpp>

#include "core/bifurcation.h"
#include "render/chart.h"

namespace sidestep::app {

nlohmann::json bifurcation_json(const OpinionParams& p, const BifurcationDiagram& d,
                                double u_low, double u_high);

// z1 against u: stable branches solid, unstable dashed, u* as a star.
chart::LineChart bifurcation_chart(const OpinionParams& p, const BifurcationDiagram& d);

}  // namespace sidestep::app
