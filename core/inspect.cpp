#include "inspect.h"

#include <algorithm>
#include <cmath>

namespace sidestep {

AircraftView view_aircraft(const Scenario& s, const State& before, const State& after,
                           const StepOutput& out, int a) {
  const std::size_t i = static_cast<std::size_t>(a);
  const Commands& c = out.commands;
  AircraftView v;
  v.time = before.time, v.id = a, v.mode = c.mode[i];
  v.heading = before.heading[i], v.desired = c.desired[i], v.nominal = c.nominal[i];
  v.safe = c.safe[i], v.opinion = c.opinion[i], v.attention = c.attention[i];
  v.infeasible = c.infeasible[i] != 0;
  std::vector<UnsafeArc> arcs;
  for (std::size_t k = 0; k < out.pair.aircraft.size(); ++k) {
    const auto [pi, pj] = out.pair.aircraft[k];
    if (pi != a && pj != a) continue;
    const int side = pi == a ? 0 : 1;
    const PairCommand& cmd = out.pair.command[k];
    NeighbourView n;
    n.id = side == 0 ? pj : pi;
    n.distance = cmd.distance;
    n.bearing = cmd.arc[side].bearing;
    n.half_width = cmd.arc[side].half_width;
    n.covers_desired = inside(cmd.arc[side], v.desired);
    n.bearing_rate = cmd.bearing_rate;
    n.blocking = n.covers_desired && std::abs(cmd.bearing_rate) < s.model.blocking_rate_eps;
    n.heading = before.heading[static_cast<std::size_t>(n.id)];
    n.attention = cmd.attention[side];
    if (k < after.pairs.size() && after.pairs[k].i == pi && after.pairs[k].j == pj)
      n.opinion = after.pairs[k].z[side], n.estimate = after.pairs[k].zhat[side];
    v.neighbours.push_back(n);
    arcs.push_back(cmd.arc[side]);
  }
  std::sort(v.neighbours.begin(), v.neighbours.end(),
            [](const NeighbourView& x, const NeighbourView& y) { return x.distance < y.distance; });
  v.free = free_headings(arcs);
  return v;
}

}  // namespace sidestep
