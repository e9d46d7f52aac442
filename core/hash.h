#pragma once
// A hash of the whole state, for determinism tests (Box2D's test_determinism).
#include <cstdint>

#include "state.h"

namespace sidestep {

std::uint64_t state_hash(const State& st);

}  // namespace sidestep
