#pragma once
// The grid of `sidestep map`: two parameter axes, each cell one encounter flown
// filter-only and with opinions (as a sweep run), to see where blocking happens and
// where opinions help.
#include <string>
#include <vector>

#include "params.h"
#include "sweep.h"

namespace sidestep {

// "KEY=FROM:TO:COUNT": COUNT values from FROM to TO inclusive.
struct GridAxis {
  std::string key;   // a --set key: opinion.k1, or a coordinate aircraft.N.start_x (m)
  double from = 0.0, to = 1.0;
  int count = 2;
  double value(int i) const { return count > 1 ? from + (to - from) * i / (count - 1) : from; }
  double spacing() const { return count > 1 ? (to - from) / (count - 1) : 1.0; }
};

// Empty error on success.
GridAxis parse_grid_axis(const std::string& text, std::string& error);

// Whether two axis keys name the same value (aircraft.01.start_x is aircraft.1.start_x).
bool same_axis_key(const std::string& a, const std::string& b);

// True for aircraft.N.start_x, start_y, target_x or target_y: an axis in metres.
bool is_coordinate_key(const std::string& key);
// Sets such a coordinate (m) after reading, so that a cell whose geometry breaks a
// rule (a target on a start) can be left without data instead of failing the map; an
// error message if N is no aircraft, else "".
std::string set_coordinate(Scenario& s, const std::string& key, double value);

// Flies every scenario both ways on `threads` threads; records in input order.
std::vector<RunRecord> fly_all(const std::vector<Scenario>& cells, int threads);

}  // namespace sidestep
