#pragma once
// Maps over a grid of two parameters: each cell is one encounter flown filter-only
// and with opinions (as a sweep run), to see where blocking happens and where
// opinions help.
#include <optional>
#include <string>
#include <vector>

#include "params.h"
#include "sweep.h"

namespace sidestep {

// "KEY=FROM:TO:COUNT": COUNT values from FROM to TO inclusive.
struct GridAxis {
  std::string key;   // a --set key (opinion.k1) or aircraft.N.{start,target}_{x,y}
  double from = 0.0, to = 1.0;
  int count = 2;
  double value(int i) const { return count > 1 ? from + (to - from) * i / (count - 1) : from; }
  double spacing() const { return count > 1 ? (to - from) / (count - 1) : 1.0; }
};

// Empty error on success.
GridAxis parse_grid_axis(const std::string& text, std::string& error);

// True for aircraft.N.start_x, start_y, target_x or target_y, which set_coordinate handles.
bool is_coordinate_key(const std::string& key);
// Sets such a coordinate (m); an error message if N is no aircraft, else "".
std::string set_coordinate(Scenario& s, const std::string& key, double value);

// Flies every scenario both ways on `threads` threads; records in input order.
std::vector<RunRecord> fly_all(const std::vector<Scenario>& cells, int threads);

}  // namespace sidestep
