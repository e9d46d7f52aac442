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

// Whether the chunk equals list[b, b + its size); list holds at least that.
bool equal_at(std::span<const AircraftPair> chunk, const std::vector<AircraftPair>& list,
              std::size_t b) {
  return std::equal(chunk.begin(), chunk.end(), list.begin() + static_cast<long>(b));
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
              w.pairs.begin() + static_cast<long>(w.base[c]));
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

bool index_pairs(const FoundPairs& found, std::vector<int>& offsets, std::vector<int>& index,
                 PairUpdateWork& w, ThreadPool* pool) {
  const std::size_t chunks = found.chunk.size();
  const std::size_t n = found.begin.empty() ? 0 : found.begin.back();
  std::size_t total = 0;
  for (const std::span<const AircraftPair>& chunk : found.chunk) total += chunk.size();
  // The index is stale iff some chunk differs from w.pairs at the chunk's own positions.
  const bool same_count = w.pairs.size() == total && offsets.size() == n + 1;
  std::atomic<bool> differs{!same_count};
  if (same_count)
    for_each_chunk(pool, chunks, [&](std::size_t c) {
      std::size_t b = 0;  // where the chunk starts in the list of all found pairs
      for (std::size_t p = 0; p < c; ++p) b += found.chunk[p].size();
      if (!equal_at(found.chunk[c], w.pairs, b)) differs.store(true, std::memory_order_relaxed);
    });
  if (!differs.load()) return false;
  w.base.resize(chunks + 1);
  w.base[0] = 0;
  for (std::size_t c = 0; c < chunks; ++c) w.base[c + 1] = w.base[c] + found.chunk[c].size();
  resize_with_headroom(w.pairs, total);
  rebuild_index(found, n, offsets, index, w, pool);
  return true;
}

void pairs_before(std::span<const AircraftPair> now, const std::vector<PairState>& before,
                  int* out) {
  if (now.empty()) return;
  auto earlier = [](const PairState& s, const AircraftPair& p) {
    return std::make_pair(s.i, s.j) < p;
  };
  std::size_t k = static_cast<std::size_t>(
      std::lower_bound(before.begin(), before.end(), now.front(), earlier) - before.begin());
  const std::size_t end = before.size();
  auto same = [&](std::size_t at, const AircraftPair& p) {
    return at < end && before[at].i == p.first && before[at].j == p.second;
  };
  for (std::size_t q = 0; q < now.size(); ++q) {
    const AircraftPair& p = now[q];
    // Most pairs stood right after the one matched last: one comparison. Both lists are
    // sorted without repeats, so a matched pair is passed at once.
    if (same(k, p)) {
      out[q] = static_cast<int>(k++);
      continue;
    }
    while (k < end && earlier(before[k], p)) ++k;
    const bool found = same(k, p);
    out[q] = found ? static_cast<int>(k) : -1;
    k += found ? 1 : 0;
  }
}

}  // namespace sidestep
