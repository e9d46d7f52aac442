#pragma once
// The opinion plot: each aircraft's z over time, with axes and tick labels. Drawn
// below the scene in frames and figures.
#include <vector>

#include "core/recording.h"
#include "draw_list.h"

namespace sidestep::render {

struct OpinionPlot {
  Point min, max;            // the box, pixels
  double time_span = 0.0;    // s, the x axis is [0, time_span]
  double z_limit = 0.0;      // the y axis is [-z_limit, z_limit]; 0: from the run
  std::size_t upto_frame = 0;  // draw frames 0..upto_frame
  bool time_marker = true;   // a vertical line at the current time
  std::size_t max_series = 12;
};

void paint_opinion_plot(DrawList& out, const Scenario& s, const Recording& rec,
                        const OpinionPlot& plot);

// Baselines for labels wanted at `wanted` (pixels, any order), in the same order: each
// pushed down until it is `spacing` below the label above it, then all pushed up where
// that ran past `hi`, so that they keep their order, stay `spacing` apart and lie in
// [lo, hi]. Empty if they do not fit.
std::vector<float> spread_labels(const std::vector<float>& wanted, float lo, float hi,
                                 float spacing);

// A round tick spacing (1, 2 or 5 times a power of ten) giving about `ticks` ticks.
double nice_step(double range, int ticks);

// The largest |z| of the run (at least 0.1), rounded up to a nice number.
double opinion_limit(const Recording& rec);
// The same from the largest |z| (e.g. RunExtent::largest_opinion of a streamed run).
double opinion_limit(double largest_abs_z);

}  // namespace sidestep::render
