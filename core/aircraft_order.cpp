#include "aircraft_order.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "grid.h"
#include "headroom.h"

namespace sidestep {

AircraftOrder order_from(std::vector<int> file) {
  AircraftOrder o;
  o.stepped.assign(file.size(), 0);
  for (std::size_t i = 0; i < file.size(); ++i)
    o.stepped[static_cast<std::size_t>(file[i])] = static_cast<int>(i);
  o.file = std::move(file);
  return o;
}

AircraftOrder spatial_order(const Scenario& s) {
  const std::size_t n = s.aircraft.size();
  if (n < kSpatialOrderFrom) return {};
  double lower_x = kInf, lower_y = kInf, upper_x = -kInf, upper_y = -kInf;
  for (const AircraftDef& a : s.aircraft) {  // NaN is left out (z_order puts it at an edge)
    lower_x = std::min(lower_x, a.start[0]), upper_x = std::max(upper_x, a.start[0]);
    lower_y = std::min(lower_y, a.start[1]), upper_y = std::max(upper_y, a.start[1]);
  }
  std::vector<std::pair<std::uint64_t, int>> keyed(n);
  for (std::size_t u = 0; u < n; ++u) {
    const Vec2 p = s.aircraft[u].start;
    keyed[u] = {z_order(p[0], p[1], lower_x, lower_y, upper_x, upper_y), static_cast<int>(u)};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<int> file(n);
  for (std::size_t i = 0; i < n; ++i) file[i] = keyed[i].second;
  // A file whose neighbours in the list are about as near in space as the Z-order's
  // (the generated crowds, numbered along a Z-order of their own box) keeps its order:
  // nothing to translate, and the step skips the order's bookkeeping.
  auto path = [&](auto at) {  // m, from each listed start to the next
    double sum = 0.0;
    for (std::size_t k = 1; k < n; ++k) {
      const Vec2 p = s.aircraft[at(k - 1)].start, q = s.aircraft[at(k)].start;
      sum += std::hypot(q[0] - p[0], q[1] - p[1]);
    }
    return sum;
  };
  const double listed = path([](std::size_t k) { return k; });
  const double z = path([&](std::size_t k) { return static_cast<std::size_t>(file[k]); });
  if (listed <= kKeepOrderPath * z) return {};
  return order_from(std::move(file));
}

Scenario in_stepped_order(const Scenario& s, const AircraftOrder& o) {
  if (o.identity()) return s;
  Scenario out = s;
  for (std::size_t i = 0; i < o.file.size(); ++i)
    out.aircraft[i] = s.aircraft[static_cast<std::size_t>(o.file[i])];
  return out;
}

namespace {

// v[file[i]] = stepped[i] for every i (v sized like stepped).
template <class T>
void to_file(const std::vector<T>& stepped, const AircraftOrder& o, std::vector<T>& v) {
  v.resize(stepped.size());
  if (stepped.size() != o.file.size()) {  // not per aircraft (empty opinions): as it is
    v = stepped;
    return;
  }
  for (std::size_t i = 0; i < stepped.size(); ++i)
    v[static_cast<std::size_t>(o.file[i])] = stepped[i];
}

// The pair (i, j) of the stepped order named by file index, and whether that turns it
// round (the file's i is the stepped j).
struct FilePair {
  AircraftPair pair;
  bool turned;
};
FilePair file_pair(int i, int j, const AircraftOrder& o) {
  const int fi = o.file[static_cast<std::size_t>(i)], fj = o.file[static_cast<std::size_t>(j)];
  return fi < fj ? FilePair{{fi, fj}, false} : FilePair{{fj, fi}, true};
}

// The permutation that sorts the pairs by their file names (i, j), of n aircraft: a
// counting sort by i, then insertion sort, which only moves a pair among those with its
// i (a handful). O(n + pairs): observers of a large run see this every step.
std::vector<std::size_t> sorted_by_file_pair(const std::vector<FilePair>& named, std::size_t n) {
  std::vector<std::size_t> start(n + 1, 0);
  for (const FilePair& f : named) ++start[static_cast<std::size_t>(f.pair.first) + 1];
  for (std::size_t a = 0; a < n; ++a) start[a + 1] += start[a];
  std::vector<std::size_t> by(named.size());
  for (std::size_t k = 0; k < named.size(); ++k)
    by[start[static_cast<std::size_t>(named[k].pair.first)]++] = k;
  for (std::size_t r = 1; r < by.size(); ++r)
    for (std::size_t q = r; q > 0 && named[by[q]].pair < named[by[q - 1]].pair; --q)
      std::swap(by[q], by[q - 1]);
  return by;
}

}  // namespace

State in_file_order(const State& st, const AircraftOrder& o) {
  State out;
  in_file_order(st, o, out);
  return out;
}

void in_file_order(const State& st, const AircraftOrder& o, State& out) {
  if (o.identity()) {
    out = st;
    return;
  }
  out.time = st.time, out.step = st.step;
  to_file(st.x, o, out.x), to_file(st.y, o, out.y), to_file(st.heading, o, out.heading);
  to_file(st.vx, o, out.vx), to_file(st.vy, o, out.vy);
  to_file(st.arrived, o, out.arrived), to_file(st.arrival_time, o, out.arrival_time);
  to_file(st.opinion, o, out.opinion);
  std::vector<FilePair> named(st.pairs.size());
  for (std::size_t k = 0; k < named.size(); ++k)
    named[k] = file_pair(st.pairs[k].i, st.pairs[k].j, o);
  resize_with_headroom(out.pairs, st.pairs.size());
  const std::vector<std::size_t> by = sorted_by_file_pair(named, o.file.size());
  for (std::size_t q = 0; q < by.size(); ++q) {
    const PairState& p = st.pairs[by[q]];
    const FilePair& f = named[by[q]];
    PairState& t = out.pairs[q];
    t = p;
    t.i = f.pair.first, t.j = f.pair.second;
    if (f.turned) std::swap(t.z[0], t.z[1]), std::swap(t.zhat[0], t.zhat[1]);
  }
}

void in_file_order(const StepOutput& in, const AircraftOrder& o, StepOutput& out) {
  if (o.identity()) {
    out = in;
    return;
  }
  const Commands& c = in.commands;
  Commands& t = out.commands;
  to_file(c.desired, o, t.desired), to_file(c.nominal, o, t.nominal), to_file(c.safe, o, t.safe);
  to_file(c.opinion, o, t.opinion), to_file(c.attention, o, t.attention);
  to_file(c.mode, o, t.mode), to_file(c.infeasible, o, t.infeasible);
  const PairCommands& p = in.pair;
  PairCommands& q = out.pair;
  const std::size_t pairs = p.aircraft.size();
  std::vector<FilePair> named(pairs);
  for (std::size_t k = 0; k < pairs; ++k)
    named[k] = file_pair(p.aircraft[k].first, p.aircraft[k].second, o);
  const std::vector<std::size_t> by = sorted_by_file_pair(named, o.file.size());
  resize_pairs(q, pairs);  // as the step sizes its own
  for (std::size_t r = 0; r < pairs; ++r) {
    const std::size_t k = by[r];
    const bool turned = named[k].turned;
    q.aircraft[r] = named[k].pair;
    const PairCommand& from = p.command[k];
    PairCommand& to = q.command[r];
    const int a = turned ? 1 : 0;  // the step's side that is the file's i
    to.arc[0] = from.arc[a], to.arc[1] = from.arc[1 - a];
    to.attention[0] = from.attention[a], to.attention[1] = from.attention[1 - a];
    to.bearing_rate = from.bearing_rate;  // the same for both sides, either way round
    to.distance = from.distance;
  }
  out.min_distance = in.min_distance, out.infeasible_count = in.infeasible_count;
}

void in_file_order(Summary& s, const AircraftOrder& o) {
  if (o.identity()) return;
  std::vector<AircraftSummary> aircraft(s.aircraft.size());
  for (std::size_t i = 0; i < s.aircraft.size(); ++i) {
    const std::size_t u = static_cast<std::size_t>(o.file[i]);
    aircraft[u] = std::move(s.aircraft[i]);
    aircraft[u].id = static_cast<int>(u);
  }
  s.aircraft = std::move(aircraft);
  for (AircraftPair& p : s.lost_pairs) p = file_pair(p.first, p.second, o).pair;
  std::sort(s.lost_pairs.begin(), s.lost_pairs.end());
}

}  // namespace sidestep
