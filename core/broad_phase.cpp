#include "broad_phase.h"

#include <algorithm>
#include <box2d/b2_dynamic_tree.h>
#include <cmath>
#include <iterator>

#include "grid.h"

namespace sidestep {

// One tree per slot; tile t's tree is slot tile_slot_[t]. Trees are kept between
// rebuilds (emptied and refilled) so that their node storage is reused.
struct BroadPhase::Trees {
  std::vector<std::unique_ptr<b2DynamicTree>> slot;
};

namespace {

// The tree stores floats: widen every box by more than the rounding of its corners,
// so the tree's answer is always a superset of the exact (double) test.
b2AABB box_around(double x, double y, double half) {
  const double pad = 1e-5 * (std::abs(x) + std::abs(y) + half) + 1e-6;
  b2AABB b;
  b.lowerBound.Set(static_cast<float>(x - half - pad), static_cast<float>(y - half - pad));
  b.upperBound.Set(static_cast<float>(x + half + pad), static_cast<float>(y + half + pad));
  return b;
}

// Collects the proxies a query box hits (Box2D's callback protocol).
struct Collector {
  const b2DynamicTree* tree = nullptr;
  int self;
  std::vector<int>* out;
  bool QueryCallback(int proxy_id) {
    const int j = static_cast<int>(reinterpret_cast<std::intptr_t>(tree->GetUserData(proxy_id)));
    if (j > self) out->push_back(j);
    return true;
  }
};

constexpr std::size_t kGrain = 1024;  // aircraft per chunk at least

}  // namespace

BroadPhase::BroadPhase() = default;
BroadPhase::~BroadPhase() = default;
BroadPhase::BroadPhase(BroadPhase&&) noexcept = default;
BroadPhase& BroadPhase::operator=(BroadPhase&&) noexcept = default;

void BroadPhase::reset(double radius) {
  trees_ = std::make_unique<Trees>();
  radius_ = radius;
  skin_ = kSkinPerRadius * radius;
  tile_ = 4.0 * (radius_ + skin_);
  tile_keys_.clear(), tile_start_.assign(1, 0), tile_slot_.clear(), free_slots_.clear();
  members_.clear(), member_proxy_.clear();
  anchor_x_.clear(), anchor_y_.clear();  // forces a rebuild
}

// The flying aircraft by tile, (key, aircraft) sorted into chunk_sorted_[0]; tile_keys_,
// tile_start_, members_. Each chunk of aircraft sorts its own on the pool; adjacent
// lists are then merged, pairs of them at once, until one is left (the same list as
// one sort: no two entries are equal).
void BroadPhase::sort_into_tiles(const State& st, ThreadPool* pool) {
  const std::size_t n = st.x.size();
  const int chunks = chunk_count(pool, n, kGrain);
  chunk_sorted_.resize(static_cast<std::size_t>(chunks));
  for_chunks(pool, n, kGrain, [&](int c, std::size_t b, std::size_t e) {
    std::vector<Keyed>& own = chunk_sorted_[static_cast<std::size_t>(c)].list;
    own.clear();
    for (std::size_t i = b; i < e; ++i)
      if (!st.arrived[i])
        own.emplace_back(grid_key(grid_cell(st.x[i], tile_), grid_cell(st.y[i], tile_)),
                         static_cast<int>(i));
    std::sort(own.begin(), own.end());
  });
  for (std::size_t lists = chunk_sorted_.size(); lists > 1; lists = (lists + 1) / 2) {
    for_chunks(pool, lists / 2, 1, [&](int, std::size_t b, std::size_t e) {
      for (std::size_t q = b; q < e; ++q) {  // list 2q takes list 2q + 1
        KeyedList& into = chunk_sorted_[2 * q];
        const std::vector<Keyed>& other = chunk_sorted_[2 * q + 1].list;
        into.spare.clear();
        into.spare.reserve(into.list.size() + other.size());
        std::merge(into.list.begin(), into.list.end(), other.begin(), other.end(),
                   std::back_inserter(into.spare));
        into.list.swap(into.spare);
      }
    });
    // The merged lists (and an odd last one) move to the front.
    for (std::size_t q = 1; 2 * q < lists; ++q) chunk_sorted_[q].list.swap(chunk_sorted_[2 * q].list);
  }
  const std::vector<Keyed>& sorted = chunk_sorted_[0].list;
  old_tile_start_.swap(tile_start_), old_member_proxy_.swap(member_proxy_);
  old_tile_keys_.swap(tile_keys_), old_tile_slot_.swap(tile_slot_);
  tile_keys_.clear(), tile_start_.clear(), members_.resize(sorted.size());
  member_proxy_.resize(sorted.size());
  for (std::size_t m = 0; m < sorted.size(); ++m) {
    if (m == 0 || sorted[m].first != sorted[m - 1].first) {
      tile_keys_.push_back(sorted[m].first);
      tile_start_.push_back(static_cast<int>(m));
    }
    members_[m] = sorted[m].second;
  }
  tile_start_.push_back(static_cast<int>(sorted.size()));
}

// tile_slot_: a tile occupied at the last fill keeps its slot; the slots of tiles no
// longer occupied go to tiles that were not, then new slots (both key lists are sorted).
// slot_old_tile_: which tile of the last fill each slot held (-1: none).
void BroadPhase::assign_slots() {
  const std::size_t tiles = tile_keys_.size(), old_tiles = old_tile_keys_.size();
  std::vector<std::unique_ptr<b2DynamicTree>>& slot = trees_->slot;
  slot_old_tile_.assign(slot.size(), -1);
  for (std::size_t o = 0; o < old_tiles; ++o)
    slot_old_tile_[static_cast<std::size_t>(old_tile_slot_[o])] = static_cast<int>(o);
  tile_slot_.assign(tiles, -1);
  std::size_t t = 0, o = 0;
  while (o < old_tiles) {
    if (t < tiles && tile_keys_[t] < old_tile_keys_[o]) ++t;
    else if (t < tiles && tile_keys_[t] == old_tile_keys_[o]) tile_slot_[t++] = old_tile_slot_[o++];
    else free_slots_.push_back(old_tile_slot_[o++]);
  }
  for (int& s : tile_slot_) {
    if (s >= 0) continue;
    if (!free_slots_.empty()) {
      s = free_slots_.back();
      free_slots_.pop_back();
    } else {
      s = static_cast<int>(slot.size());
      slot.push_back(std::make_unique<b2DynamicTree>());
    }
  }
  slot_old_tile_.resize(slot.size(), -1);
}

// Empties the trees of the last fill and fills each tile's tree with its aircraft, one
// slot after the other (what a slot held is emptied just before it is filled).
void BroadPhase::fill_trees(const State& st, ThreadPool* pool) {
  assign_slots();
  std::vector<std::unique_ptr<b2DynamicTree>>& slot = trees_->slot;
  auto empty_slot = [&](std::size_t s) {
    const int old = slot_old_tile_[s];
    if (old < 0) return;
    const std::size_t o = static_cast<std::size_t>(old);
    for (int m = old_tile_start_[o]; m < old_tile_start_[o + 1]; ++m)
      slot[s]->DestroyProxy(old_member_proxy_[static_cast<std::size_t>(m)]);
  };
  for (int s : free_slots_) empty_slot(static_cast<std::size_t>(s));  // no tile takes these
  for_chunks(pool, tile_keys_.size(), 64, [&](int, std::size_t b, std::size_t e) {
    for (std::size_t t = b; t < e; ++t) {
      const std::size_t s = static_cast<std::size_t>(tile_slot_[t]);
      empty_slot(s);
      b2DynamicTree& tree = *slot[s];
      for (int m = tile_start_[t]; m < tile_start_[t + 1]; ++m) {
        const std::size_t q = static_cast<std::size_t>(m);
        const std::size_t i = static_cast<std::size_t>(members_[q]);
        void* id = reinterpret_cast<void*>(static_cast<std::intptr_t>(i));
        member_proxy_[q] = tree.CreateProxy(box_around(st.x[i], st.y[i], 0.0), id);
      }
    }
  });
}

// Candidates: every j > i within radius + skin of i. The trees give those within it per
// axis, a square; the circle keeps pi / 4 of them, and the exact test of every step until
// the next rebuild checks only those (a pair farther apart cannot come within the radius
// before an aircraft has moved half the skin). A thousandth of the skin more covers the
// rounding of both distances.
void BroadPhase::query(const State& st, ThreadPool* pool, int chunks) {
  const std::size_t n = st.x.size();
  chunk_candidates_.resize(static_cast<std::size_t>(chunks));
  const double reach = radius_ + skin_;
  const double keep = radius_ + 1.001 * skin_, keep2 = keep * keep;
  for_chunks(pool, n, kGrain, [&](int c, std::size_t b, std::size_t e) {
    std::vector<AircraftPair>& out = chunk_candidates_[static_cast<std::size_t>(c)].list;
    out.clear();
    std::vector<int> near;
    Collector collect{nullptr, 0, &near};
    for (std::size_t i = b; i < e; ++i) {
      if (st.arrived[i]) continue;
      near.clear();
      collect.self = static_cast<int>(i);
      const b2AABB box = box_around(st.x[i], st.y[i], reach);
      for (long cx = grid_cell(st.x[i] - reach, tile_); cx <= grid_cell(st.x[i] + reach, tile_); ++cx)
        for (long cy = grid_cell(st.y[i] - reach, tile_); cy <= grid_cell(st.y[i] + reach, tile_);
             ++cy) {
          const std::uint64_t key = grid_key(cx, cy);
          const auto it = std::lower_bound(tile_keys_.begin(), tile_keys_.end(), key);
          if (it == tile_keys_.end() || *it != key) continue;
          const int slot = tile_slot_[static_cast<std::size_t>(it - tile_keys_.begin())];
          const b2DynamicTree& tree = *trees_->slot[static_cast<std::size_t>(slot)];
          collect.tree = &tree;
          tree.Query(&collect, box);
        }
      std::sort(near.begin(), near.end());
      for (int j : near) {
        const double dx = st.x[static_cast<std::size_t>(j)] - st.x[i];
        const double dy = st.y[static_cast<std::size_t>(j)] - st.y[i];
        if (dx * dx + dy * dy <= keep2) out.emplace_back(static_cast<int>(i), j);
      }
    }
  });
}

void BroadPhase::rebuild(const State& st, ThreadPool* pool, int chunks) {
  ++rebuilds_;
  sort_into_tiles(st, pool);
  fill_trees(st, pool);
  anchor_x_ = st.x, anchor_y_ = st.y;
  query(st, pool, chunks);
  candidate_chunks_ = chunks;
}

void BroadPhase::find_pairs(const State& st, double radius, ThreadPool* pool,
                            std::vector<AircraftPair>& out) {
  FoundPairs found;
  find_chunks(st, radius, pool, found);
  out.clear();
  for (const auto& chunk : found.chunk) out.insert(out.end(), chunk.begin(), chunk.end());
}

// The exact test on the candidates (the same expression as the all-pairs search),
// and in the same pass whether some flying aircraft moved more than half the skin
// since the last rebuild: then the candidates may miss pairs, and it returns false.
bool BroadPhase::exact_pairs(const State& st, ThreadPool* pool, int chunks) {
  const std::size_t n = st.x.size();
  if (chunks != candidate_chunks_ || anchor_x_.size() != n) return false;
  const double r2 = radius_ * radius_, limit2 = 0.25 * skin_ * skin_;
  chunk_pairs_.resize(static_cast<std::size_t>(chunks));
  chunk_found_.assign(static_cast<std::size_t>(chunks), 0);
  std::vector<char> far(static_cast<std::size_t>(chunks), 0);
  for_chunks(pool, n, kGrain, [&](int c, std::size_t b, std::size_t e) {
    const std::size_t cc = static_cast<std::size_t>(c);
    const double *x = st.x.data(), *y = st.y.data(), *ax = anchor_x_.data(), *ay = anchor_y_.data();
    const std::uint8_t* arrived = st.arrived.data();
    int moved = 0;  // over the whole chunk, without a branch: the loop vectorises
    for (std::size_t i = b; i < e; ++i) {
      const double dx = x[i] - ax[i], dy = y[i] - ay[i];
      moved |= static_cast<int>(dx * dx + dy * dy > limit2) & static_cast<int>(arrived[i] == 0);
    }
    if (moved != 0) {
      far[cc] = 1;
      return;
    }
    const std::vector<AircraftPair>& candidates = chunk_candidates_[cc].list;
    std::vector<AircraftPair>& pairs = chunk_pairs_[cc].list;
    if (pairs.size() < candidates.size()) pairs.resize(candidates.size());
    std::size_t found = 0;
    for (const AircraftPair& p : candidates) {  // branch-free: the test is a coin toss
      const std::size_t i = static_cast<std::size_t>(p.first), j = static_cast<std::size_t>(p.second);
      const double dx = st.x[j] - st.x[i];
      const double dy = st.y[j] - st.y[i];
      pairs[found] = p;
      found += static_cast<std::size_t>(dx * dx + dy * dy <= r2) &
               static_cast<std::size_t>(!st.arrived[i]) & static_cast<std::size_t>(!st.arrived[j]);
    }
    chunk_found_[cc] = found;
  });
  return std::none_of(far.begin(), far.end(), [](char f) { return f != 0; });
}

void BroadPhase::find_chunks(const State& st, double radius, ThreadPool* pool,
                             FoundPairs& out) {
  const std::size_t n = st.x.size();
  if (!trees_ || radius != radius_) reset(radius);
  const int chunks = chunk_count(pool, n, kGrain);
  if (!exact_pairs(st, pool, chunks)) {
    rebuild(st, pool, chunks);
    exact_pairs(st, pool, chunks);
  }
  out.chunk.resize(static_cast<std::size_t>(chunks));
  out.begin.resize(static_cast<std::size_t>(chunks) + 1);
  for (int c = 0; c < chunks; ++c) {
    const std::size_t cc = static_cast<std::size_t>(c);
    out.chunk[cc] = std::span<const AircraftPair>(chunk_pairs_[cc].list.data(), chunk_found_[cc]);
  }
  for (int c = 0; c <= chunks; ++c) out.begin[static_cast<std::size_t>(c)] = chunk_begin(n, c, chunks);
}

}  // namespace sidestep
