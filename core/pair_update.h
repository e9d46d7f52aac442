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
  std::vector<int> fill;                // per aircraft: the next free entry of its row
  struct alignas(64) Later {            // per chunk: for the later chunks' aircraft
    std::vector<int> list;              // a - (end of the chunk): its pairs' count, then
  };                                    // where the chunk writes the next of them
  std::vector<Later> later;
};

// Keep the opinion state of pairs that persist, start new pairs neutral and drop the
// rest, so st.pairs matches `found`. The index: per aircraft a, the k of the pairs
// that involve a, in increasing k, at index[offsets[a]] to index[offsets[a + 1]];
// rebuilt when it was not built for these pairs. Returns whether st.pairs changed.
// pool may be null.
bool update_pairs(const FoundPairs& found, State& st, std::vector<int>& offsets,
                  std::vector<int>& index, PairUpdateWork& w, ThreadPool* pool);

}  // namespace sidestep
