#include "encounters.h"

#include <algorithm>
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

void split_pairs(std::span<const AircraftPair> pairs, std::size_t n, int chunks,
                 FoundPairs& out) {
  out.chunk.clear(), out.begin.clear();
  std::size_t from = 0;
  out.begin.push_back(0);
  for (int c = 0; c < chunks; ++c) {
    const std::size_t end_aircraft =
        n * static_cast<std::size_t>(c + 1) / static_cast<std::size_t>(chunks);
    const auto it = std::partition_point(
        pairs.begin() + static_cast<long>(from), pairs.end(),
        [&](const AircraftPair& p) { return static_cast<std::size_t>(p.first) < end_aircraft; });
    const std::size_t to = static_cast<std::size_t>(it - pairs.begin());
    out.chunk.push_back(pairs.subspan(from, to - from));
    out.begin.push_back(end_aircraft);
    from = to;
  }
}

}  // namespace sidestep
