#pragma once
// Four-lane helpers for the files compiled with -mavx (core/batch_math_avx.cpp,
// core/flight_avx.cpp, core/pair_geometry_avx.cpp), and included by those only: an inline function compiled
// both with and without AVX could be picked by the linker for the wrong callers. Each
// gives the bits of the scalar code it names, lane by lane.
#include <immintrin.h>

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace sidestep::avx::lanes {

inline constexpr double kPi = 3.14159265358979323846;  // angles.h's
inline constexpr double kTwoPi = 2.0 * kPi;

// if_set where mask is set, else if_clear; mask lanes all ones or all zeros (a
// comparison's). Bitwise, not _mm256_blendv_pd: GCC rewrites that blend as a comparison
// of the mask with zero, which AVX (without AVX2) has no 256-bit instruction for, and
// falls back to one lane at a time.
inline __m256d select(__m256d mask, __m256d if_set, __m256d if_clear) {
  return _mm256_or_pd(_mm256_and_pd(mask, if_set), _mm256_andnot_pd(mask, if_clear));
}

// All bits set in the lanes whose byte flags[0, 4) is 0.
inline __m256d zero_flags(const std::uint8_t* flags) {
  std::int32_t four = 0;
  std::memcpy(&four, flags, sizeof four);
  const __m256d as_double = _mm256_cvtepi32_pd(_mm_cvtepu8_epi32(_mm_cvtsi32_si128(four)));
  return _mm256_cmp_pd(as_double, _mm256_setzero_pd(), _CMP_EQ_OQ);
}

// angles.h's wrap() on its fast path; a lane outside its range (or NaN) is set in `slow`,
// for the scalar code to redo.
inline __m256d wrap(__m256d a, __m256d& slow) {
  const __m256d shifted = _mm256_add_pd(a, _mm256_set1_pd(kPi));
  slow = _mm256_or_pd(slow, _mm256_cmp_pd(shifted, _mm256_set1_pd(-kTwoPi), _CMP_NGT_UQ));
  slow = _mm256_or_pd(slow, _mm256_cmp_pd(shifted, _mm256_set1_pd(2.0 * kTwoPi), _CMP_NLT_UQ));
  const __m256d below = _mm256_cmp_pd(shifted, _mm256_setzero_pd(), _CMP_LT_OQ);
  const __m256d above = _mm256_cmp_pd(shifted, _mm256_set1_pd(kTwoPi), _CMP_GE_OQ);
  const __m256d turn = select(below, _mm256_set1_pd(kTwoPi), _mm256_and_pd(above, _mm256_set1_pd(-kTwoPi)));
  return _mm256_sub_pd(_mm256_add_pd(shifted, turn), _mm256_set1_pd(kPi));
}

// Appends base + l to list[count, ...) for every lane l set in mask, lowest first: the
// lanes the scalar code redoes (rare, so a short loop over the set bits).
inline void list_lanes(__m256d mask, std::size_t base, std::uint32_t* list, std::size_t& count) {
  for (int bits = _mm256_movemask_pd(mask); bits != 0; bits &= bits - 1)
    list[count++] = static_cast<std::uint32_t>(base) + static_cast<std::uint32_t>(__builtin_ctz(bits));
}

// std::clamp(v, lo, hi) as libstdc++ computes it: min(max(v, lo), hi).
inline __m256d clamp(__m256d v, __m256d lo, __m256d hi) {
  const __m256d m = select(_mm256_cmp_pd(v, lo, _CMP_LT_OQ), lo, v);
  return select(_mm256_cmp_pd(hi, m, _CMP_LT_OQ), hi, m);
}

}  // namespace sidestep::avx::lanes
