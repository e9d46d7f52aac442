#pragma once
// The order the aircraft are stepped in. A file may list its aircraft in any order,
// but the step is fastest when aircraft near in space are near in memory: each
// thread's chunk is then one region of the airspace and few of its pairs reach into
// what another thread writes (docs/scaling.md, "Files in random order"). SteppedRun
// steps a large scenario in the Z-order of its starts and gives states, outputs and
// summaries back in the file's order, with the same bits as a step in the file's
// order (StepWork's file_index; tests/test_aircraft_order.cpp).
#include <vector>

#include "metrics.h"
#include "params.h"
#include "state.h"
#include "step_output.h"

namespace sidestep {

struct AircraftOrder {
  std::vector<int> file;     // file[i]: the file's index of the i-th aircraft stepped
  std::vector<int> stepped;  // stepped[u]: where the file's aircraft u is stepped
  bool identity() const { return file.empty(); }
};

// Scenarios with fewer aircraft (two of the step's 2,048-aircraft chunks) are stepped in
// file order: their arrays fit in the cache whatever the order (the order's gain was
// measured at 100k and 1M aircraft).
inline constexpr std::size_t kSpatialOrderFrom = 4096;

// A file keeps its order when the path through its starts in the listed order is at
// most this many times the path in the Z-order (-): it is about as local already.
inline constexpr double kKeepOrderPath = 1.25;

// The Z-order of the starts over their bounding box (ties by file index); the identity
// (empty) for fewer than kSpatialOrderFrom aircraft or a file about as local already.
AircraftOrder spatial_order(const Scenario& s);

// The order that steps the file's aircraft file[0], file[1], ... (a permutation).
AircraftOrder order_from(std::vector<int> file);

// s with its aircraft in the stepped order.
Scenario in_stepped_order(const Scenario& s, const AircraftOrder& o);

// A state or step output of the stepped order in the file's order: per-aircraft
// arrays permuted, pairs named by file index (i < j, sides swapped where that turns
// a pair round) and sorted by (i, j), as a step in file order leaves them. The forms
// with `out` reuse its storage (an observer of a reordered run gets one every step).
State in_file_order(const State& st, const AircraftOrder& o);
void in_file_order(const State& st, const AircraftOrder& o, State& out);
void in_file_order(const StepOutput& in, const AircraftOrder& o, StepOutput& out);

// A summary accumulated in the stepped order: aircraft entries and lost pairs back
// in the file's order and ids.
void in_file_order(Summary& s, const AircraftOrder& o);

}  // namespace sidestep
