#pragma once
// Which aircraft are near which, with Box2D's dynamic tree (the only file that
// includes Box2D is broad_phase.cpp). One b2DynamicTree per occupied square tile of
// 4 (radius + skin) (Box2D 2.4's greedy insertion builds poor trees from 100k
// spread-out points, 30 us per query, see docs/scaling.md), holding a proxy per
// flying aircraft of the tile. The trees are queried with a box of the sensing radius
// plus a skin, and the candidates found are kept until some aircraft has moved half
// the skin (a Verlet list), so most steps only check the candidates' exact distances.
// A rebuild sorts the aircraft by tile and refills the trees tile by tile, on the pool.
// A tile keeps its tree from one rebuild to the next, so the trees' node arrays have
// grown to their tiles' sizes and refilling them allocates nothing.
#include <cstdint>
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

  // The same pairs in chunks by aircraft range (the pool's split of the aircraft), without
  // the copy into one list; `out` points into this object until the next call.
  void find_chunks(const State& st, double radius, ThreadPool* pool, FoundPairs& out);

  // How many times the candidates were rebuilt from the tree (for tests and tuning).
  long rebuilds() const { return rebuilds_; }

  // The Verlet skin, m per m of radius: candidates within radius + skin, rebuilt once an
  // aircraft has moved half the skin (docs/scaling.md, "The Verlet skin retuned").
  static constexpr double kSkinPerRadius = 0.75;

 private:
  struct Trees;  // the tiles' b2DynamicTrees (Box2D types stay in the .cpp)
  void reset(double radius);
  void rebuild(const State& st, ThreadPool* pool, int chunks);
  void sort_into_tiles(const State& st, ThreadPool* pool);
  void assign_slots();
  void fill_trees(const State& st, ThreadPool* pool);
  void query(const State& st, ThreadPool* pool, int chunks);
  bool exact_pairs(const State& st, ThreadPool* pool, int chunks);

  std::unique_ptr<Trees> trees_;
  double radius_ = 0.0, skin_ = 0.0, tile_ = 1.0;  // m
  std::vector<double> anchor_x_, anchor_y_;  // m, positions at the last rebuild
  // The flying aircraft (key, aircraft) sorted by tile, chunk by chunk on the pool and
  // then merged into chunk_sorted_[0]; per occupied tile its key, where its aircraft
  // start in `members_` and the slot of its tree; per member its proxy in that tree.
  using Keyed = std::pair<std::uint64_t, int>;
  struct alignas(64) KeyedList {
    std::vector<Keyed> list, spare;  // spare: the merge's output, reused
  };
  std::vector<KeyedList> chunk_sorted_;
  std::vector<std::uint64_t> tile_keys_, old_tile_keys_;
  std::vector<int> tile_start_, tile_slot_, members_, member_proxy_;
  // The last fill, to empty the trees; per slot the tile of the last fill it held.
  std::vector<int> old_tile_start_, old_tile_slot_, old_member_proxy_, slot_old_tile_;
  std::vector<int> free_slots_;  // slots that no tile holds, for tiles that appear
  // Per chunk of aircraft [b, e): the candidate pairs (i, j > i) with i in the chunk,
  // sorted; and the pairs of the last call (the first chunk_found_[c] entries). Each
  // list on its own cache line: the threads grow them at once (no false sharing).
  struct alignas(64) PairList {
    std::vector<AircraftPair> list;
  };
  std::vector<PairList> chunk_candidates_, chunk_pairs_;
  std::vector<std::size_t> chunk_found_;
  int candidate_chunks_ = 0;  // the chunk count the candidates were made with
  long rebuilds_ = 0;
};

}  // namespace sidestep
