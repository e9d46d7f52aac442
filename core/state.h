#pragma once
// The changing state (MuJoCo's mjData): plain arrays that a test can copy, hash
// and compare. Structure of arrays, indexed by aircraft id.
#include <cstdint>
#include <vector>

#include "params.h"

namespace sidestep {

// One encounter pair (i < j) and its opinions about which side to pass on.
struct PairState {
  int i = 0, j = 0;
  double z[2] = {0.0, 0.0};     // opinions of i and of j about this encounter
  double zhat[2] = {0.0, 0.0};  // low-passed estimates (E11): i's of z_j, j's of z_i
  bool estimate_started = false;  // false until the first estimate seeds the low-pass
};

struct State {
  double time = 0.0;       // s
  std::int64_t step = 0;   // steps taken
  std::vector<double> x, y;     // m, positions
  std::vector<double> heading;  // rad
  std::vector<double> vx, vy;   // m/s, velocity flown on the last step (p'), for beta_dot
  std::vector<std::uint8_t> arrived;  // 1 once within goal_tolerance of the target
  std::vector<double> arrival_time;   // s, valid where arrived
  std::vector<PairState> pairs;       // sorted by (i, j)
  std::vector<double> opinion;        // z_i per aircraft with opinion.coupling = network, else empty
};

// The state at t = 0: aircraft at their starts, heading towards their targets
// unless an initial heading is given.
State initial_state(const Scenario& s);

inline Vec2 position(const State& st, std::size_t i) { return {st.x[i], st.y[i]}; }

bool all_arrived(const State& st);

}  // namespace sidestep
