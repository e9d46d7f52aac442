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
// rest, so st.pairs matches `found`. The index: per aircraft a, the k of the pairs
// that involve a, in increasing k, at index[offsets[a]] to index[offsets[a + 1]];
// rebuilt when it was not built for these pairs. Returns whether st.pairs changed.
// pool may be null.
bool update_pairs(const FoundPairs& found, State& st, std::vector<int>& offsets,
                  std::vector<int>& index, PairUpdateWork& w, ThreadPool* pool);

}  // namespace sidestep
