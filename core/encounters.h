#pragma once
// Which aircraft interact: every pair of flying aircraft closer than the sensing radius.
#include <utility>
#include <vector>

#include "params.h"
#include "state.h"

namespace sidestep {

using AircraftPair = std::pair<int, int>;  // (i, j) with i < j

// All-pairs search, sorted by (i, j). Arrived aircraft take no part.
void find_pairs(const Scenario& s, const State& st, std::vector<AircraftPair>& out);

// Keep the opinion state of pairs that persist, start new pairs neutral and drop the
// rest, so st.pairs matches `pairs` (both sorted). Returns false when nothing changed.
bool update_pair_states(const std::vector<AircraftPair>& pairs, State& st);

}  // namespace sidestep
