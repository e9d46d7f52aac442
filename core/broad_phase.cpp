#include "broad_phase.h"

#include <algorithm>
#include <box2d/b2_dynamic_tree.h>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace sidestep {

struct BroadPhase::Tree {
  double tile = 1.0;  // m, side of a tile
  std::unordered_map<std::uint64_t, b2DynamicTree> tiles;
  std::vector<int> proxy;            // per aircraft: its proxy in its tile's tree, -1 once arrived
  std::vector<std::uint64_t> where;  // per aircraft: its tile

  long cell(double v) const {  // clamped: far-out coordinates share an edge tile
    return static_cast<long>(std::clamp(std::floor(v / tile), -1e9, 1e9));
  }
  static std::uint64_t key(long cx, long cy) {
    return (static_cast<std::uint64_t>(cx) << 32) ^ (static_cast<std::uint64_t>(cy) & 0xffffffffULL);
  }
  std::uint64_t tile_of(double x, double y) const { return key(cell(x), cell(y)); }
  void insert(std::size_t i, double x, double y, const b2AABB& box) {
    where[i] = tile_of(x, y);
    void* id = reinterpret_cast<void*>(static_cast<std::intptr_t>(i));
    proxy[i] = tiles[where[i]].CreateProxy(box, id);
  }
  void remove(std::size_t i) { tiles[where[i]].DestroyProxy(proxy[i]), proxy[i] = -1; }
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

}  // namespace

BroadPhase::BroadPhase() = default;
BroadPhase::~BroadPhase() = default;
BroadPhase::BroadPhase(BroadPhase&&) noexcept = default;
BroadPhase& BroadPhase::operator=(BroadPhase&&) noexcept = default;

void BroadPhase::reset(const State& st, double radius) {
  const std::size_t n = st.x.size();
  tree_ = std::make_unique<Tree>();
  tree_->proxy.assign(n, -1), tree_->where.assign(n, 0);
  radius_ = radius;
  skin_ = 0.25 * radius;  // rebuild after an aircraft moved radius / 8 (measured, docs/scaling.md)
  tree_->tile = 4.0 * (radius_ + skin_);
  for (std::size_t i = 0; i < n; ++i)
    if (!st.arrived[i]) tree_->insert(i, st.x[i], st.y[i], box_around(st.x[i], st.y[i], 0.0));
  anchor_x_.clear(), anchor_y_.clear();  // forces a rebuild
}

bool BroadPhase::moved_too_far(const State& st, ThreadPool* pool) const {
  const std::size_t n = st.x.size();
  if (anchor_x_.size() != n) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  std::vector<char> far(pool ? pool->size() : 1, 0);
  auto check = [&](int c, std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      const double dx = st.x[i] - anchor_x_[i], dy = st.y[i] - anchor_y_[i];
      if (dx * dx + dy * dy > limit2 && !st.arrived[i]) { far[c] = 1; return; }
    }
  };
  if (pool) pool->for_chunks(n, check, 4096); else check(0, 0, n);
  return std::any_of(far.begin(), far.end(), [](char f) { return f != 0; });
}

void BroadPhase::rebuild(const State& st, ThreadPool* pool) {
  ++rebuilds_;
  const std::size_t n = st.x.size();
  Tree& t = *tree_;
  std::vector<int>& proxy = t.proxy;
  const bool first = anchor_x_.size() != n;
  for (std::size_t i = 0; i < n; ++i) {
    if (proxy[i] < 0) continue;
    if (st.arrived[i]) {
      t.remove(i);
      continue;
    }
    const b2AABB box = box_around(st.x[i], st.y[i], 0.0);
    if (t.tile_of(st.x[i], st.y[i]) != t.where[i]) {  // crossed into another tile
      t.remove(i), t.insert(i, st.x[i], st.y[i], box);
      continue;
    }
    const b2Vec2 moved(first ? 0.0f : static_cast<float>(st.x[i] - anchor_x_[i]),
                       first ? 0.0f : static_cast<float>(st.y[i] - anchor_y_[i]));
    t.tiles[t.where[i]].MoveProxy(proxy[i], box, moved);
  }
  anchor_x_ = st.x, anchor_y_ = st.y;

  // Candidates: every j > i whose proxy lies within radius + skin of i (per axis).
  const int chunks = pool ? pool->chunks(n, 256) : 1;
  chunk_candidates_.resize(static_cast<std::size_t>(chunks));
  std::vector<std::vector<int>> counts(static_cast<std::size_t>(chunks));
  auto query = [&](int c, std::size_t b, std::size_t e) {
    std::vector<int>& out = chunk_candidates_[static_cast<std::size_t>(c)];
    std::vector<int>& count = counts[static_cast<std::size_t>(c)];
    out.clear(), count.assign(e - b, 0);
    Collector collect{nullptr, 0, &out};
    for (std::size_t i = b; i < e; ++i) {
      if (proxy[i] < 0) continue;
      const std::size_t before = out.size();
      collect.self = static_cast<int>(i);
      const double reach = radius_ + skin_;
      const b2AABB box = box_around(st.x[i], st.y[i], reach);
      for (long cx = t.cell(st.x[i] - reach); cx <= t.cell(st.x[i] + reach); ++cx)
        for (long cy = t.cell(st.y[i] - reach); cy <= t.cell(st.y[i] + reach); ++cy) {
          const auto tile = t.tiles.find(Tree::key(cx, cy));  // read only: safe on threads
          if (tile == t.tiles.end()) continue;
          collect.tree = &tile->second;
          tile->second.Query(&collect, box);
        }
      std::sort(out.begin() + static_cast<long>(before), out.end());
      count[i - b] = static_cast<int>(out.size() - before);
    }
  };
  if (pool) pool->for_chunks(n, query, 256); else query(0, 0, n);
  candidate_offsets_.assign(n + 1, 0);
  candidates_.clear();
  for (int c = 0; c < chunks; ++c) {
    const std::size_t b = chunk_begin(n, c, chunks);
    const std::vector<int>& count = counts[static_cast<std::size_t>(c)];
    for (std::size_t k = 0; k < count.size(); ++k)
      candidate_offsets_[b + k + 1] = candidate_offsets_[b + k] + count[k];
    candidates_.insert(candidates_.end(), chunk_candidates_[static_cast<std::size_t>(c)].begin(),
                       chunk_candidates_[static_cast<std::size_t>(c)].end());
  }
}

void BroadPhase::find_pairs(const State& st, double radius, ThreadPool* pool,
                            std::vector<AircraftPair>& out) {
  FoundPairs found;
  find_pieces(st, radius, pool, found);
  out.clear();
  for (const auto& piece : found.piece) out.insert(out.end(), piece.begin(), piece.end());
}

void BroadPhase::find_pieces(const State& st, double radius, ThreadPool* pool,
                             FoundPairs& out) {
  const std::size_t n = st.x.size();
  if (!tree_ || tree_->proxy.size() != n || radius != radius_) reset(st, radius);
  if (moved_too_far(st, pool)) rebuild(st, pool);

  // The exact test on the candidates: the same expression as the all-pairs search.
  const double r2 = radius * radius;
  const int chunks = pool ? pool->chunks(n, 1024) : 1;
  chunk_pairs_.resize(static_cast<std::size_t>(chunks));
  auto exact = [&](int c, std::size_t b, std::size_t e) {
    std::vector<AircraftPair>& pairs = chunk_pairs_[static_cast<std::size_t>(c)];
    pairs.clear();
    for (std::size_t i = b; i < e; ++i) {
      if (st.arrived[i]) continue;
      for (int q = candidate_offsets_[i]; q < candidate_offsets_[i + 1]; ++q) {
        const int j = candidates_[static_cast<std::size_t>(q)];
        if (st.arrived[static_cast<std::size_t>(j)]) continue;
        const double dx = st.x[static_cast<std::size_t>(j)] - st.x[i];
        const double dy = st.y[static_cast<std::size_t>(j)] - st.y[i];
        if (dx * dx + dy * dy <= r2) pairs.emplace_back(static_cast<int>(i), j);
      }
    }
  };
  if (pool) pool->for_chunks(n, exact, 1024); else exact(0, 0, n);
  out.piece.assign(chunk_pairs_.begin(), chunk_pairs_.end());
  out.begin.resize(static_cast<std::size_t>(chunks) + 1);
  for (int c = 0; c <= chunks; ++c) out.begin[static_cast<std::size_t>(c)] = chunk_begin(n, c, chunks);
}

}  // namespace sidestep
