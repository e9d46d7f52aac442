#include "encounters.h"

#include <cmath>

namespace sidestep {

void find_pairs(const Scenario& s, const State& st, std::vector<AircraftPair>& out) {
  out.clear();
  const int n = static_cast<int>(st.x.size());
  const double r2 = s.model.sensing_radius * s.model.sensing_radius;
  for (int i = 0; i < n; ++i) {
    if (st.arrived[i]) continue;
    for (int j = i + 1; j < n; ++j) {
      if (st.arrived[j]) continue;
      const double dx = st.x[j] - st.x[i], dy = st.y[j] - st.y[i];
      if (dx * dx + dy * dy <= r2) out.emplace_back(i, j);
    }
  }
}

static bool same_pairs(const std::vector<AircraftPair>& pairs, const State& st) {
  if (pairs.size() != st.pairs.size()) return false;
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (pairs[k].first != st.pairs[k].i || pairs[k].second != st.pairs[k].j) return false;
  return true;
}

bool update_pair_states(const std::vector<AircraftPair>& pairs, State& st,
                        std::vector<PairState>& next) {
  if (same_pairs(pairs, st)) return false;  // the usual case: nobody came or went
  next.resize(pairs.size());  // assigned below: no push_back in the sequential merge
  std::size_t k = 0;
  for (std::size_t q = 0; q < pairs.size(); ++q) {
    const AircraftPair& p = pairs[q];
    while (k < st.pairs.size() &&
           std::make_pair(st.pairs[k].i, st.pairs[k].j) < p) ++k;
    if (k < st.pairs.size() && st.pairs[k].i == p.first && st.pairs[k].j == p.second) {
      next[q] = st.pairs[k];
    } else {
      next[q] = PairState{};
      next[q].i = p.first, next[q].j = p.second;
    }
  }
  st.pairs.swap(next);
  return true;
}

}  // namespace sidestep
