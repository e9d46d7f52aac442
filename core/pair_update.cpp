#include "pair_update.h"

#include <algorithm>
#include <atomic>

#include "headroom.h"

namespace sidestep {

namespace {

// fn(c) for every chunk c of the found pairs, spread over the pool's threads.
template <class Fn>
void for_each_chunk(ThreadPool* pool, std::size_t chunks, const Fn& fn) {
  for_chunks(pool, chunks, 1, [&](int, std::size_t b, std::size_t e) {
    for (std::size_t c = b; c < e; ++c) fn(c);
  });
}

// The first position in a list sorted by i whose i is at least `aircraft`.
template <class Pair, class First>
std::size_t first_of(const std::vector<Pair>& list, std::size_t aircraft, const First& first) {
  const auto it = std::partition_point(list.begin(), list.end(), [&](const Pair& p) {
    return static_cast<std::size_t>(first(p)) < aircraft;
  });
  return static_cast<std::size_t>(it - list.begin());
}

int pair_i(const PairState& p) { return p.i; }

// Whether the chunk equals list[b, b + its size) in (i, j); list holds at least that.
template <class Pair, class Same>
bool equal_at(std::span<const AircraftPair> chunk, const std::vector<Pair>& list, std::size_t b,
              const Same& same) {
  return std::equal(chunk.begin(), chunk.end(), list.begin() + static_cast<long>(b), same);
}

bool same_state(const AircraftPair& p, const PairState& s) {
  return p.first == s.i && p.second == s.j;
}
bool same_pair(const AircraftPair& p, const AircraftPair& q) { return p == q; }

// The merge of one chunk: persisting pairs keep their state, new ones start neutral.
void merge_chunk(std::span<const AircraftPair> chunk, const std::vector<PairState>& old,
                 std::size_t k, std::size_t end, PairState* out) {
  for (const AircraftPair& p : chunk) {
    while (k < end && std::make_pair(old[k].i, old[k].j) < p) ++k;
    if (k < end && old[k].i == p.first && old[k].j == p.second) {
      *out++ = old[k];
    } else {
      *out = PairState{};
      out->i = p.first, out->j = p.second;
      ++out;
    }
  }
}

// st.pairs becomes the found pairs, each chunk merged with its part of the old list.
void merge(const FoundPairs& found, std::size_t total, State& st, PairUpdateWork& w,
           ThreadPool* pool) {
  resize_with_headroom(w.next, total);
  for_each_chunk(pool, found.chunk.size(), [&](std::size_t c) {
    const std::size_t old_begin = first_of(st.pairs, found.begin[c], pair_i);
    const std::size_t old_end = first_of(st.pairs, found.begin[c + 1], pair_i);
    merge_chunk(found.chunk[c], st.pairs, old_begin, old_end, w.next.data() + w.base[c]);
  });
  st.pairs.swap(w.next);
}

// The index, built chunk by chunk (chunk c owns the rows of its aircraft and writes
// only those, so the threads share the work evenly):
// 1. count each own pair in the rows of its aircraft in the chunk; a pair whose j lies
//    in a later chunk goes on the chunk's cross list instead (in a spatially ordered
//    crowd only pairs across a chunk's edge);
// 2. add the earlier chunks' cross pairs to the rows they name, then offsets and the
//    write position of every row;
// 3. fill: first the earlier chunks' cross pairs, then the own pairs, each in pair
//    order. Every row lists its pairs in increasing k, as one pass over all pairs would.
void rebuild_index(const FoundPairs& found, std::size_t n, std::vector<int>& offsets,
                   std::vector<int>& index, PairUpdateWork& w, ThreadPool* pool) {
  const std::size_t chunks = found.chunk.size();
  offsets.resize(n + 1);
  offsets[0] = 0;
  w.fill.resize(n);  // first the row lengths, then where the row is written next
  w.cross.resize(chunks);
  w.row_total.assign(chunks, 0), w.row_base.assign(chunks, 0);
  // fn(k, j) for each earlier chunk's cross pair whose j lies in [b, e), in pair order.
  auto for_cross_into = [&](std::size_t c, std::size_t b, std::size_t e, const auto& fn) {
    for (std::size_t p = 0; p < c; ++p)
      for (const PairUpdateWork::Cross& x : w.cross[p].list)
        if (static_cast<std::size_t>(x.j) >= b && static_cast<std::size_t>(x.j) < e) fn(x.k, x.j);
  };
  for_each_chunk(pool, chunks, [&](std::size_t c) {  // 1. count
    const std::size_t b = found.begin[c], e = found.begin[c + 1];
    std::vector<PairUpdateWork::Cross>& cross = w.cross[c].list;
    std::fill(w.fill.begin() + static_cast<long>(b), w.fill.begin() + static_cast<long>(e), 0);
    cross.clear();
    int k = static_cast<int>(w.base[c]);
    for (const AircraftPair& q : found.chunk[c]) {
      const std::size_t j = static_cast<std::size_t>(q.second);
      ++w.fill[static_cast<std::size_t>(q.first)];
      if (j < e) ++w.fill[j];
      else cross.push_back({k, q.second});
      ++k;
    }
    std::copy(found.chunk[c].begin(), found.chunk[c].end(),
              w.indexed.begin() + static_cast<long>(w.base[c]));
  });
  for_each_chunk(pool, chunks, [&](std::size_t c) {  // 2a. row lengths
    const std::size_t b = found.begin[c], e = found.begin[c + 1];
    for_cross_into(c, b, e, [&](int, int j) { ++w.fill[static_cast<std::size_t>(j)]; });
    std::size_t total = 0;
    for (std::size_t a = b; a < e; ++a) total += static_cast<std::size_t>(w.fill[a]);
    w.row_total[c] = total;
  });
  for (std::size_t c = 1; c < chunks; ++c) w.row_base[c] = w.row_base[c - 1] + w.row_total[c - 1];
  resize_with_headroom(index, chunks == 0 ? 0 : w.row_base[chunks - 1] + w.row_total[chunks - 1]);
  for_each_chunk(pool, chunks, [&](std::size_t c) {  // 2b. offsets and write positions
    const std::size_t b = found.begin[c], e = found.begin[c + 1];
    int running = static_cast<int>(w.row_base[c]);
    for (std::size_t a = b; a < e; ++a) {
      const int length = w.fill[a];
      w.fill[a] = running;
      running += length;
      offsets[a + 1] = running;
    }
  });
  for_each_chunk(pool, chunks, [&](std::size_t c) {  // 3. fill
    const std::size_t b = found.begin[c], e = found.begin[c + 1];
    for_cross_into(c, b, e, [&](int k, int j) {
      index[static_cast<std::size_t>(w.fill[static_cast<std::size_t>(j)]++)] = 2 * k + 1;
    });
    int k = static_cast<int>(w.base[c]);
    for (const AircraftPair& q : found.chunk[c]) {
      const std::size_t j = static_cast<std::size_t>(q.second);
      index[static_cast<std::size_t>(w.fill[static_cast<std::size_t>(q.first)]++)] = 2 * k;
      if (j < e) index[static_cast<std::size_t>(w.fill[j]++)] = 2 * k + 1;
      ++k;
    }
  });
}

}  // namespace

bool update_pairs(const FoundPairs& found, State& st, std::vector<int>& offsets,
                  std::vector<int>& index, PairUpdateWork& w, ThreadPool* pool) {
  const std::size_t chunks = found.chunk.size();
  const std::size_t n = found.begin.empty() ? 0 : found.begin.back();
  std::size_t total = 0;
  for (const std::span<const AircraftPair>& chunk : found.chunk) total += chunk.size();
  // Both lists are sorted by (i, j): one of `total` pairs holds the found pairs iff
  // each chunk equals it at the chunk's own positions. Pairs outside the chunks'
  // aircraft (none in a state made by step) make the counts differ.
  const bool same_count = st.pairs.size() == total;
  const bool indexed_count = w.indexed.size() == total && offsets.size() == n + 1;
  std::atomic<unsigned> differs{0};  // 1: st.pairs differs, 2: the index does (any chunk)
  for_each_chunk(pool, chunks, [&](std::size_t c) {
    const std::span<const AircraftPair> chunk = found.chunk[c];
    std::size_t b = 0;  // where the chunk starts in the list of all found pairs
    for (std::size_t p = 0; p < c; ++p) b += found.chunk[p].size();
    const bool pairs = !same_count || !equal_at(chunk, st.pairs, b, same_state);
    const bool indexed = pairs || !indexed_count || !equal_at(chunk, w.indexed, b, same_pair);
    if (pairs || indexed)
      differs.fetch_or((pairs ? 1u : 0u) | (indexed ? 2u : 0u), std::memory_order_relaxed);
  });
  const bool changed = !same_count || (differs.load() & 1u) != 0;
  const bool stale = changed || !indexed_count || (differs.load() & 2u) != 0;
  if (!stale) return false;
  w.base.resize(chunks + 1);
  w.base[0] = 0;
  for (std::size_t c = 0; c < chunks; ++c) w.base[c + 1] = w.base[c] + found.chunk[c].size();
  if (changed) merge(found, total, st, w, pool);
  resize_with_headroom(w.indexed, total);
  rebuild_index(found, n, offsets, index, w, pool);
  return changed;
}

}  // namespace sidestep
