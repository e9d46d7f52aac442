#pragma once
// Uniform draws in [0, 1) for the tests' random cases: a key and a counter through
// core/rng.h's splitmix64, so every case is the same on every machine.
#include <cstdint>

#include "core/rng.h"

namespace sidestep {

struct Random {
  std::uint64_t key, n = 0;
  double uniform() { return unit_uniform(splitmix64(key ^ n++)); }
};

}  // namespace sidestep
