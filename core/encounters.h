#pragma once
// Which aircraft interact: every pair of flying aircraft closer than the sensing radius.
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "params.h"
#include "state.h"

namespace sidestep {

using AircraftPair = std::pair<int, int>;  // (i, j) with i < j

// All-pairs search, sorted by (i, j). Arrived aircraft take no part.
void find_pairs(const Scenario& s, const State& st, std::vector<AircraftPair>& out);

// The pairs found, in chunks: chunk c holds the pairs with i in [begin[c], begin[c+1]),
// sorted by (i, j); begin[0] = 0 and begin.back() = the aircraft count.
struct FoundPairs {
  std::vector<std::span<const AircraftPair>> chunk;
  std::vector<std::size_t> begin;
};

// Cuts a list sorted by (i, j) into `chunks` chunks at aircraft n c / chunks.
void split_pairs(std::span<const AircraftPair> pairs, std::size_t n, int chunks,
                 FoundPairs& out);

}  // namespace sidestep
