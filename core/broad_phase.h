#pragma once
// Which aircraft are near which, with Box2D's dynamic tree (the only file that
// includes Box2D is broad_phase.cpp). A proxy per flying aircraft, in the tree of its
// square tile (one b2DynamicTree per tile of 4 (radius + skin): Box2D 2.4's greedy
// insertion builds poor trees from 100k spread-out points, 30 us per query, see
// docs/scaling.md). The trees are queried with a box of the sensing radius plus a
// skin, and the candidates found are kept until some aircraft has moved half the
// skin (a Verlet list), so most steps only check the candidates' exact distances.
#include <memory>
#include <vector>

#include "encounters.h"
#include "state.h"
#include "thread_pool.h"

namespace sidestep {

class BroadPhase {
 public:
  BroadPhase();
  ~BroadPhase();
  BroadPhase(const BroadPhase&) = delete;
  BroadPhase& operator=(const BroadPhase&) = delete;
  BroadPhase(BroadPhase&&) noexcept;
  BroadPhase& operator=(BroadPhase&&) noexcept;

  // Every pair (i < j) of flying aircraft at most `radius` (m, finite) apart, sorted
  // by (i, j): exactly the pairs of the all-pairs find_pairs. pool may be null.
  void find_pairs(const State& st, double radius, ThreadPool* pool,
                  std::vector<AircraftPair>& out);

  // The same pairs in pieces by aircraft range (one per chunk of the pool), without
  // the copy into one list; `out` points into this object until the next call.
  void find_pieces(const State& st, double radius, ThreadPool* pool, FoundPairs& out);

  // How many times the candidates were rebuilt from the tree (for tests and tuning).
  long rebuilds() const { return rebuilds_; }

 private:
  struct Tree;  // the b2DynamicTrees of the tiles and the proxy ids
  void reset(const State& st, double radius);
  void rebuild(const State& st, ThreadPool* pool);
  bool moved_too_far(const State& st, ThreadPool* pool) const;

  std::unique_ptr<Tree> tree_;
  double radius_ = 0.0, skin_ = 0.0;      // m
  std::vector<double> anchor_x_, anchor_y_;  // m, positions at the last rebuild
  std::vector<int> candidate_offsets_, candidates_;  // per aircraft i: the j > i (CSR)
  std::vector<std::vector<int>> chunk_candidates_;   // scratch, per chunk
  std::vector<std::vector<AircraftPair>> chunk_pairs_;  // scratch, per chunk
  long rebuilds_ = 0;
};

}  // namespace sidestep
