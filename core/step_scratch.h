#pragma once
// The step's private working memory, reused between steps to avoid allocation: the
// pair search and its index, per-chunk reductions, caches, and the worker threads.
// Only the step (core/simulation.cpp) reads it; observers see core/step_output.h.
#include <cstdint>
#include <memory>
#include <vector>

#include "broad_phase.h"
#include "encounters.h"
#include "pair_update.h"
#include "safety_filter.h"
#include "thread_pool.h"

namespace sidestep {

// One chunk's buffer for an aircraft's arcs, grown to the most arcs an aircraft of
// the chunk had; each on its own cache line, so that a thread growing its buffer
// never invalidates the line another thread reads its buffer from (false sharing).
struct alignas(64) ChunkArcs {
  std::vector<UnsafeArc> arcs;
};

// One chunk's working arrays of stage 3, for a block of at most kPairs of its pairs at a
// time: what a pair needs between the chunk's batches of atan2, acos, tanh and cos stays
// in the L1 cache (22 KB) instead of going through memory (a million aircraft: half a
// million pairs x 72 bytes per step); on its own cache lines, one per chunk.
struct alignas(64) PairBlock {
  static constexpr std::size_t kPairs = 256;
  double dx[kPairs], dy[kPairs], bearing[kPairs];  // m, m, rad: from the first in the file to
  std::uint8_t flipped[kPairs];                    //   the second; flipped 1: from j to i
  double barrier_h[kPairs];                        // m^2, h of E4
  // Each filled with a function's argument, then replaced by its value in one batch:
  double half_width_i[kPairs], half_width_j[kPairs];  // cos(Delta), then Delta (rad), of each side
  double heading_gap_cos[kPairs];                  // theta_first - theta_second (rad), then its cos
  double rate_ratio_tanh[kPairs];                  // beta_dot / eps (-), then its tanh
  std::size_t pair[kPairs];                        // which pairs: their k
  AircraftPair ends[kPairs];                       // their (i, j)
  int before[kPairs];                              // where each stood before the step, or -1
};

// One chunk's working arrays of stage 5, for a block of at most kAircraft of its aircraft
// at a time: the noise drawn and the new heading's sine and cosine stay in the L1 cache
// (6 KB) between the batch that makes them and the loop that uses them; one per chunk.
struct alignas(64) FlightBlock {
  static constexpr std::size_t kAircraft = 256;
  double noise[kAircraft];                         // standard normal draws
  double sin_heading[kAircraft], cos_heading[kAircraft];  // of the new heading
};

struct StepScratch {
  StepScratch(int threads, std::vector<int> file_index);

  // Per aircraft: its index in the file (StepWork); empty when stepped in file order.
  std::vector<int> file_index;

  // Who interacts this step.
  FoundPairs found;                           // this step's pairs, in chunks
  std::vector<AircraftPair> pairs;            // the all-pairs search's list (found points in)
  std::vector<std::uint8_t> pairs_arrived;    // State::arrived when pairs were found (all-pairs)
  std::vector<int> pair_offsets, pair_index;  // per aircraft: its pairs (CSR), entries 2 k + side
  PairUpdateWork pair_update;                 // this step's pairs in one list (.pairs)
  BroadPhase broad_phase;                     // used when model.sensing_radius is finite

  // Per aircraft: what later stages need of Scenario::aircraft, copied in stage 2 in
  // one pass, so that the pair stages read 8-byte arrays, not 100-byte entries.
  std::vector<double> target_x, target_y;        // m
  std::vector<double> speed;                     // m/s, aircraft_speed
  std::vector<double> bias;                      // -, b_i of E8
  std::vector<std::uint8_t> guided;              // AircraftDef::opinion: flies with opinions
  bool aircraft_fixed = false;                   // copied once by fix_aircraft, not per step
  // Per aircraft.
  std::vector<double> to_target_x, to_target_y;  // unit vector to the target
  std::vector<std::uint64_t> noise_key;          // its noise stream's key
  unsigned long long noise_seed = 0;             // the seed noise_key was made for

  // Per pair.
  // The pairs after the step: stage 3 writes each pair's (i, j), estimates and its
  // opinions before the step, stage 4 replaces each side's opinion by the stepped one,
  // and stage 6 swaps the list into State::pairs instead of copying.
  std::vector<PairState> pairs_next;
  std::vector<int> pair_before;                  // where it stood in State::pairs, or -1 (new)
  std::vector<double> margin_i, margin_j;        // m^2/s, E5 on each side's desired heading

  // Per aircraft, network coupling.
  std::vector<double> opinion_next;              // z_i after the step, swapped in by stage 6

  // Per chunk.
  std::vector<PairBlock> pair_blocks;  // stage 3's working arrays
  std::vector<FlightBlock> flight_blocks;  // stage 5's
  std::vector<ChunkArcs> chunk_arcs;   // one aircraft's arcs
  std::vector<double> chunk_min;       // m, the closest pair
  std::vector<int> chunk_infeasible;   // infeasible aircraft

  double estimate_gain = 0.0;              // low_pass_gain(estimate_tau, dt), cached
  double gain_tau = -1.0, gain_dt = -1.0;  // s, what estimate_gain was made for
  std::unique_ptr<ThreadPool> pool;        // null: one thread
};

}  // namespace sidestep
