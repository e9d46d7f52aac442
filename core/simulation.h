#pragma once
// One simulation step in two phases (RVO2's doStep): every aircraft computes its
// command from the previous state only, then all integrate. Aircraft order never
// changes the result.
#include <cstdint>
#include <memory>
#include <vector>

#include "broad_phase.h"
#include "encounters.h"
#include "pair_update.h"
#include "params.h"
#include "safety_filter.h"
#include "state.h"
#include "thread_pool.h"

namespace sidestep {

enum class Mode : std::uint8_t { cruising, avoiding, blocking, arrived };

const char* mode_name(Mode m);

// What each aircraft decided during the last step (from the state before it).
struct Commands {
  std::vector<double> desired;    // rad, theta*, towards the target
  std::vector<double> nominal;    // rad, theta_n, opinion-guided (= desired without opinions)
  std::vector<double> safe;       // rad, theta_s, the filter's output
  std::vector<double> opinion;    // z of the pair that steers the nominal heading
  std::vector<double> attention;  // 1/s, the largest attention over the aircraft's pairs
  std::vector<Mode> mode;         // Def. 1, judged on the desired heading
  std::vector<std::uint8_t> infeasible;  // 1: the unsafe arcs covered the whole circle
};

// Per-pair quantities of the last step, in the order of State::pairs.
struct PairCommands {
  std::vector<UnsafeArc> arc_i, arc_j;   // i's arc against j and j's against i
  std::vector<double> attention_i, attention_j;  // 1/s, E9 for each side
  std::vector<double> bearing_rate;      // rad/s, beta_dot (the same for both sides)
  std::vector<double> distance;          // m
  std::vector<double> dx, dy, bearing;   // m, m, rad: from i to j
  std::vector<double> z_next_i, z_next_j, zhat_next_i, zhat_next_j;
};

// One chunk's scratch for an aircraft's arcs, on its own cache line: the threads
// push_back into their vectors all the time, and headers sharing a line would make
// every push_back a cache miss for the other thread (false sharing).
struct alignas(64) ChunkArcs {
  std::vector<UnsafeArc> arcs;
};

// Scratch and outputs of a step, reused between steps to avoid allocation. It owns the
// worker threads of the parallel step: every thread count gives the same bits.
struct StepWork {
  explicit StepWork(int threads = 1);

  Commands commands;
  PairCommands pair;
  FoundPairs found;                           // this step's pairs, = State::pairs (i, j)
  std::vector<AircraftPair> pairs;            // the all-pairs search's list (found points in)
  std::vector<std::uint8_t> pairs_arrived;    // State::arrived when pairs were found (all-pairs)
  std::vector<int> pair_offsets, pair_index;  // per aircraft: its pairs (CSR)
  PairUpdateWork pair_update;                 // scratch of update_pairs
  std::vector<ChunkArcs> chunk_arcs;          // per chunk: one aircraft's arcs
  std::vector<double> chunk_min;              // per chunk: the closest pair, m
  std::vector<int> chunk_infeasible;          // per chunk: infeasible aircraft
  std::vector<double> to_target_x, to_target_y;  // per aircraft, unit vector to the target
  std::vector<double> sin_heading, cos_heading;  // per aircraft, of the new heading
  std::vector<std::uint64_t> noise_key;          // per aircraft, its noise stream's key
  unsigned long long noise_seed = 0;             // the seed noise_key was made for
  double estimate_gain = 0.0;                    // low_pass_gain(estimate_tau, dt), cached
  double gain_tau = -1.0, gain_dt = -1.0;        // s, what estimate_gain was made for
  double min_distance = kInf;   // m, the closest pair at the start of the step
  int infeasible_count = 0;     // aircraft whose arcs covered the circle this step
  BroadPhase broad_phase;       // used when model.sensing_radius is finite
  std::unique_ptr<ThreadPool> pool;  // null: one thread
};

// Advance the state by one step of s.sim.dt.
void step(const Scenario& s, State& st, StepWork& work);

}  // namespace sidestep
