#pragma once
// What a step decided, for its observers: the metrics, the trace and the recording,
// the renderer and the editor. Plain arrays, overwritten by every step; the step's
// private scratch (caches, the broad phase, the thread pool) is in core/step_scratch.h.
#include <cstdint>
#include <vector>

#include "encounters.h"
#include "headroom.h"
#include "params.h"
#include "safety_filter.h"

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

// One pair's quantities of the last step, packed into one cache line: stage 4 reads them
// once for each of the pair's two aircraft, the second through the per-aircraft index,
// so a jump to a pair costs one line, not one per quantity.
struct alignas(64) PairCommand {
  // Per side, [0] the pair's i and [1] its j, so that an aircraft selects its side by index.
  UnsafeArc arc[2];                      // i's arc against j, j's against i
  double attention[2] = {0.0, 0.0};      // 1/s, E9 of each side
  double bearing_rate = 0.0;             // rad/s, beta_dot (the same for both sides)
  double distance = 0.0;                 // m
};

// Per-pair quantities of the last step, pair k being the k-th pair the step found
// (the order of State::pairs after it, sorted by (i, j)).
struct PairCommands {
  std::vector<AircraftPair> aircraft;  // (i, j), i < j
  std::vector<PairCommand> command;    // what the step computed for the pair
};

// Every per-pair array of p sized to `pairs`, with the step's headroom (core/headroom.h).
inline void resize_pairs(PairCommands& p, std::size_t pairs) {
  resize_with_headroom(p.aircraft, pairs), resize_with_headroom(p.command, pairs);
}

struct StepOutput {
  Commands commands;
  PairCommands pair;
  double min_distance = kInf;  // m, the closest pair at the start of the step
  int infeasible_count = 0;    // aircraft whose arcs covered the circle this step
  bool rebuilt = false;        // the broad phase rebuilt its candidates (core/broad_phase.h)
};

}  // namespace sidestep
