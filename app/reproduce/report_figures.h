#pragma once
// The report's figures from the experiments' results (file names: figure_files.h).
#include <string>
#include <vector>

#include "render/chart.h"
#include "results.h"

namespace sidestep::app::repro {

struct Figure {
  std::string file;  // relative to the report's folder
  chart::Image image;
};

std::vector<Figure> report_figures(const ReproductionResults& r, const chart::Font& font);

// z(t) of a run with the first second after the first opinion enlarged as an inset
// (the flip-flop of the symmetric crossing is a few hundredths of a second per flip).
chart::LineChart opinions_with_inset(const Scenario& s, const std::string& title, const Trace& every_step,
                                     const OpinionTransient& transient);

}  // namespace sidestep::app::repro
