#include "inspect.h"

#include <algorithm>
#include <cmath>

#include "run.h"
#include "simulation.h"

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

std::vector<AircraftView> inspect_window(const Scenario& s, const InspectWindow& w,
                                         const std::function<void(std::int64_t)>& counter) {
  std::vector<AircraftView> views;
  State st = initial_state(s);
  StepWork work(1);
  fix_aircraft(s, work);
  const std::int64_t last = max_steps(s);
  constexpr double kSlack = 1e-9;  // s: a step's time is a sum of dt
  long in_window = 0;
  while (st.step < last && !all_arrived(st) && st.time <= w.to + kSlack) {
    const bool wanted = st.time >= w.from - kSlack && in_window++ % w.every == 0;
    if (!wanted) {
      step(s, st, work);
    } else {
      const State before = st;  // the neighbours' headings and the time of the row
      step(s, st, work);
      views.push_back(view_aircraft(s, before, st, work.output, w.aircraft));
    }
    if (counter && st.step % 100 == 0) counter(st.step);
  }
  return views;
}

std::optional<InspectWindow> longest_spell_window(const Scenario& s, const Summary& summary,
                                                  int aircraft, long every) {
  const int a = aircraft >= 0 ? aircraft : longest_spell_aircraft(summary);
  if (a < 0 || static_cast<std::size_t>(a) >= summary.aircraft.size()) return std::nullopt;
  const AircraftSummary& as = summary.aircraft[static_cast<std::size_t>(a)];
  if (!as.longest_blocking_start) return std::nullopt;
  const double dt = s.sim.dt;  // one step before the spell and one after it
  return InspectWindow{a, *as.longest_blocking_start - dt, *as.longest_blocking_start + as.longest_blocking,
                       every};
}

nlohmann::json aircraft_view_json(const AircraftView& v) {
  nlohmann::json free = nlohmann::json::array(), neighbours = nlohmann::json::array();
  for (const HeadingInterval& f : v.free) free.push_back({f.from, f.to});
  for (const NeighbourView& n : v.neighbours)
    neighbours.push_back({{"id", n.id}, {"distance", n.distance}, {"bearing", n.bearing},
                          {"half_width", n.half_width}, {"covers_desired", n.covers_desired},
                          {"bearing_rate", n.bearing_rate}, {"blocking", n.blocking},
                          {"heading", n.heading}, {"opinion", n.opinion}, {"estimate", n.estimate},
                          {"attention", n.attention}});
  return {{"t", v.time}, {"mode", mode_name(v.mode)}, {"infeasible", v.infeasible},
          {"heading", v.heading}, {"desired", v.desired}, {"nominal", v.nominal}, {"safe", v.safe},
          {"opinion", v.opinion}, {"attention", v.attention}, {"free", free},
          {"neighbours", neighbours}};
}

}  // namespace sidestep
