#pragma once
// The bifurcation diagram as a chart (its JSON: core/bifurcation_json.h).

#include "core/bifurcation.h"
#include "render/chart.h"

namespace sidestep::app {

// z1 against u: stable branches solid, unstable dashed, u* as a star.
chart::LineChart bifurcation_chart(const OpinionParams& p, const BifurcationDiagram& d);

}  // namespace sidestep::app
