#pragma once
// Standard normal deviates of many noise streams at one counter, each with the bits of
// standard_normal (core/rng.h): the ziggurat's rectangle test, where 98.8 % of draws
// end, for four streams at a time on CPUs with AVX2, and the scalar code for the rest.
#include <cstddef>
#include <cstdint>

namespace sidestep {

// out[k] = standard_normal(keys[k], counter) for k < n.
void batch_standard_normal(const std::uint64_t* keys, std::uint64_t counter, double* out,
                           std::size_t n);

}  // namespace sidestep
