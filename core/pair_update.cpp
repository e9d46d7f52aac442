#include "pair_update.h"

#include <algorithm>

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
int found_i(const AircraftPair& p) { return p.first; }

// Whether chunk c equals list[b, e) in (i, j).
template <class Pair, class Same>
bool equal_chunk(std::span<const AircraftPair> chunk, const std::vector<Pair>& list,
                 std::size_t b, std::size_t e, const Same& same) {
  if (e - b != chunk.size()) return false;
  for (std::size_t q = 0; q < chunk.size(); ++q)
    if (!same(chunk[q], list[b + q])) return false;
  return true;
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

// The index, built chunk by chunk in three passes (chunk c owns the rows of its
// aircraft; each pass scans only its own pairs, so the threads share the work evenly):
// 1. count: own[a] for its aircraft, and later[c][a] for the later chunks' aircraft
//    that its pairs name as j; 2. offsets: row a starts with the pairs (i, a) of
//    chunks 0, 1, ... in turn (later[p][a] becomes where chunk p writes them), then
//    its own chunk's pairs; 3. fill, each chunk in pair order. Every row lists its
//    pairs in increasing k, as one pass over all pairs would.
void rebuild_index(const FoundPairs& found, std::size_t n, std::vector<int>& offsets,
                   std::vector<int>& index, PairUpdateWork& w, ThreadPool* pool) {
  const std::size_t chunks = found.chunk.size();
  offsets.resize(n + 1);
  offsets[0] = 0;
  w.fill.resize(n);  // first own counts, then where the own chunk writes next
  w.later.resize(chunks);
  w.row_total.assign(chunks, 0), w.row_base.assign(chunks, 0);
  for_each_chunk(pool, chunks, [&](std::size_t c) {  // 1. count
    const std::size_t b = found.begin[c], e = found.begin[c + 1];
    std::vector<int>& later = w.later[c].list;
    std::fill(w.fill.begin() + static_cast<long>(b), w.fill.begin() + static_cast<long>(e), 0);
    later.assign(n - e, 0);
    for (const AircraftPair& q : found.chunk[c]) {
      const std::size_t j = static_cast<std::size_t>(q.second);
      ++w.fill[static_cast<std::size_t>(q.first)];
      if (j < e) ++w.fill[j];
      else ++later[j - e];
    }
    std::copy(found.chunk[c].begin(), found.chunk[c].end(),
              w.indexed.begin() + static_cast<long>(w.base[c]));
  });
  for_each_chunk(pool, chunks, [&](std::size_t c) {  // 2a. row lengths
    const std::size_t b = found.begin[c], e = found.begin[c + 1];
    std::size_t total = 0;
    for (std::size_t a = b; a < e; ++a) {
      int length = w.fill[a];
      for (std::size_t p = 0; p < c; ++p) length += w.later[p].list[a - found.begin[p + 1]];
      offsets[a + 1] = length;
      total += static_cast<std::size_t>(length);
    }
    w.row_total[c] = total;
  });
  for (std::size_t c = 1; c < chunks; ++c) w.row_base[c] = w.row_base[c - 1] + w.row_total[c - 1];
  index.resize(chunks == 0 ? 0 : w.row_base[chunks - 1] + w.row_total[chunks - 1]);
  for_each_chunk(pool, chunks, [&](std::size_t c) {  // 2b. offsets and write positions
    const std::size_t b = found.begin[c], e = found.begin[c + 1];
    int running = static_cast<int>(w.row_base[c]);
    for (std::size_t a = b; a < e; ++a) {
      int at = running;
      for (std::size_t p = 0; p < c; ++p) {
        int& later = w.later[p].list[a - found.begin[p + 1]];
        const int count = later;
        later = at, at += count;
      }
      w.fill[a] = at;
      running += offsets[a + 1];
      offsets[a + 1] = running;
    }
  });
  for_each_chunk(pool, chunks, [&](std::size_t c) {  // 3. fill
    const std::size_t e = found.begin[c + 1];
    std::vector<int>& later = w.later[c].list;
    int k = static_cast<int>(w.base[c]);
    for (const AircraftPair& q : found.chunk[c]) {
      const std::size_t j = static_cast<std::size_t>(q.second);
      index[static_cast<std::size_t>(w.fill[static_cast<std::size_t>(q.first)]++)] = k;
      if (j < e) index[static_cast<std::size_t>(w.fill[j]++)] = k;
      else index[static_cast<std::size_t>(later[j - e]++)] = k;
      ++k;
    }
  });
}

}  // namespace

bool update_pairs(const FoundPairs& found, State& st, std::vector<int>& offsets,
                  std::vector<int>& index, PairUpdateWork& w, ThreadPool* pool) {
  const std::size_t chunks = found.chunk.size();
  const std::size_t n = found.begin.empty() ? 0 : found.begin.back();
  w.base.resize(chunks + 1);
  w.base[0] = 0;
  for (std::size_t c = 0; c < chunks; ++c) w.base[c + 1] = w.base[c] + found.chunk[c].size();
  const std::size_t total = w.base[chunks];
  w.old_begin.resize(chunks), w.old_end.resize(chunks);
  w.changed.resize(chunks), w.stale.resize(chunks);
  // One pass: each chunk against its part of the last step's pairs and, when those
  // are the same, of the pairs the index was built for.
  for_each_chunk(pool, chunks, [&](std::size_t c) {
    const std::size_t b = found.begin[c], e = found.begin[c + 1];
    const std::span<const AircraftPair> chunk = found.chunk[c];
    w.old_begin[c] = first_of(st.pairs, b, pair_i);
    w.old_end[c] = first_of(st.pairs, e, pair_i);
    w.changed[c] = !equal_chunk(chunk, st.pairs, w.old_begin[c], w.old_end[c], same_state);
    w.stale[c] = w.changed[c] || !equal_chunk(chunk, w.indexed, first_of(w.indexed, b, found_i),
                                              first_of(w.indexed, e, found_i), same_pair);
  });
  const auto any = [](const std::vector<char>& v) {
    return std::any_of(v.begin(), v.end(), [](char f) { return f != 0; });
  };
  // Pairs outside the chunks' aircraft (none in a state made by step) count as changes.
  const bool changed = any(w.changed) || st.pairs.size() != total;
  const bool stale = changed || any(w.stale) || w.indexed.size() != total || offsets.size() != n + 1;
  if (changed) {
    w.next.resize(total);
    for_each_chunk(pool, chunks, [&](std::size_t c) {
      merge_chunk(found.chunk[c], st.pairs, w.old_begin[c], w.old_end[c], w.next.data() + w.base[c]);
    });
    st.pairs.swap(w.next);
  }
  if (stale) {
    w.indexed.resize(total);
    rebuild_index(found, n, offsets, index, w, pool);
  }
  return changed;
}

}  // namespace sidestep
