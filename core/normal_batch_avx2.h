#pragma once
// The AVX2 half of batch_standard_normal: compiled with -mavx2 in its own file, called
// only on CPUs that have AVX2. It includes no inline function of ours, so that no copy
// built for AVX2 can stand in for the baseline one at link time.
#include <cstddef>
#include <cstdint>

namespace sidestep::avx2 {

// For the first 4 floor(n / 4) streams: the draw where it ends in its layer's rectangle,
// NaN where it needs the wedge or the tail (the caller's scalar code), whose indices go to
// redo[0, redo_count) in increasing order (room for n). Returns how many were done.
std::size_t standard_normal_rectangles(const std::uint64_t* keys, std::uint64_t counter,
                                       double* out, std::size_t n, std::uint32_t* redo,
                                       std::size_t& redo_count);

}  // namespace sidestep::avx2
