#pragma once
// This step's pairs in one list and their per-aircraft index (CSR), from the pairs
// found in chunks by aircraft range, so that T threads share the index: chunk c writes
// only its own part, and the result is the same for every chunk count. And where each
// pair stood in the state before the step, whose opinions it carries over.
#include <cstddef>
#include <span>
#include <vector>

#include "encounters.h"
#include "state.h"
#include "thread_pool.h"

namespace sidestep {

// Scratch of index_pairs, reused between steps.
struct PairUpdateWork {
  std::vector<AircraftPair> pairs;      // this step's pairs (i, j), the ones the index is for
  std::vector<std::size_t> base;        // per chunk: where its pairs start in the new list
  std::vector<std::size_t> row_total, row_base;  // per chunk: its aircraft's index entries
  std::vector<int> fill;                // per aircraft: its row's length, then next free entry
  struct Cross {                        // pair k of a chunk whose j lies in a later chunk
    int k, j;
  };
  struct alignas(64) CrossList {        // per chunk, in pair order
    std::vector<Cross> list;
  };
  std::vector<CrossList> cross;
};

// w.pairs becomes the found pairs in one list, pair k at position k. The index: per
// aircraft a, its pairs k in increasing k at index[offsets[a]] to index[offsets[a + 1]],
// each entry 2 k + side (side 0: a is the pair's i, 1: its j; index_pair and index_side
// take them apart); rebuilt only when it was not built for these pairs. Returns whether
// it was rebuilt. pool may be null.
bool index_pairs(const FoundPairs& found, std::vector<int>& offsets, std::vector<int>& index,
                 PairUpdateWork& w, ThreadPool* pool);

// For each pair of `now` (sorted by (i, j)), the position of the same (i, j) in `before`
// (sorted by (i, j): the pairs before the step), whose opinions carry over, or -1 for a
// pair that is new and starts neutral; into out[0, now.size()). One binary search, then
// a merge of the two lists: the step calls it per block of pairs, instead of merging
// every pair's state into a new list.
void pairs_before(std::span<const AircraftPair> now, const std::vector<PairState>& before,
                  int* out);

// An index entry's pair k and the aircraft's side of it (0: the pair's i, 1: its j):
// the side comes with the entry, so the step does not read the pair to find it.
inline std::size_t index_pair(int entry) { return static_cast<std::size_t>(entry) >> 1; }
inline int index_side(int entry) { return entry & 1; }

}  // namespace sidestep
