#pragma once
// st.pairs and its per-aircraft index (CSR) from the pairs found this step, in
// chunks by aircraft range, so that T threads share the merge and the index: chunk c
// writes only its own part, and the result is the same for every chunk count.
#include <cstddef>
#include <vector>

#include "encounters.h"
#include "state.h"
#include "thread_pool.h"

namespace sidestep {

// Scratch of update_pairs, reused between steps.
struct PairUpdateWork {
  std::vector<AircraftPair> indexed;    // the (i, j) the PairIndex was built for
  std::vector<PairState> next;          // the merged list before it is swapped in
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

// Keep the opinion state of pairs that persist, start new pairs neutral and drop the
// rest, so st.pairs matches `found`. The index: per aircraft a, its pairs k in
// increasing k at index[offsets[a]] to index[offsets[a + 1]], each entry 2 k + side
// (side 0: a is the pair's i, 1: its j; index_pair and index_side take them apart);
// rebuilt when it was not built for these pairs. Returns whether st.pairs changed.
// pool may be null.
bool update_pairs(const FoundPairs& found, State& st, std::vector<int>& offsets,
                  std::vector<int>& index, PairUpdateWork& w, ThreadPool* pool);

// An index entry's pair k and the aircraft's side of it (0: the pair's i, 1: its j):
// the side comes with the entry, so the step does not read the pair to find it.
inline std::size_t index_pair(int entry) { return static_cast<std::size_t>(entry) >> 1; }
inline int index_side(int entry) { return entry & 1; }

}  // namespace sidestep
