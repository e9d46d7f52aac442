#include "normal_batch_avx2.h"

#include <immintrin.h>

#include <cmath>

#include "normal_tables.h"

namespace sidestep::avx2 {

namespace {

// a * c mod 2^64 in each lane (AVX2 multiplies 32 x 32 -> 64 bits only).
__m256i multiply(__m256i a, __m256i c) {
  const __m256i low = _mm256_mul_epu32(a, c);
  const __m256i cross = _mm256_add_epi64(_mm256_mul_epu32(_mm256_srli_epi64(a, 32), c),
                                         _mm256_mul_epu32(a, _mm256_srli_epi64(c, 32)));
  return _mm256_add_epi64(low, _mm256_slli_epi64(cross, 32));
}

// core/rng.h's splitmix64, lane by lane.
__m256i splitmix64(__m256i x) {
  x = _mm256_add_epi64(x, _mm256_set1_epi64x(static_cast<long long>(0x9e3779b97f4a7c15ULL)));
  x = multiply(_mm256_xor_si256(x, _mm256_srli_epi64(x, 30)),
               _mm256_set1_epi64x(static_cast<long long>(0xbf58476d1ce4e5b9ULL)));
  x = multiply(_mm256_xor_si256(x, _mm256_srli_epi64(x, 27)),
               _mm256_set1_epi64x(static_cast<long long>(0x94d049bb133111ebULL)));
  return _mm256_xor_si256(x, _mm256_srli_epi64(x, 31));
}

// The exact double of each lane, all below 2^53 (as static_cast<double> gives): each
// 32-bit half as the mantissa of 2^52 + half, less 2^52, then high * 2^32 + low.
__m256d to_double(__m256i u) {
  const __m256i two52_bits = _mm256_set1_epi64x(0x4330000000000000LL);
  const __m256d two52 = _mm256_set1_pd(0x1p52);
  const __m256i low_half = _mm256_and_si256(u, _mm256_set1_epi64x(0xffffffffLL));
  const __m256d low = _mm256_sub_pd(_mm256_castsi256_pd(_mm256_or_si256(low_half, two52_bits)), two52);
  const __m256d high =
      _mm256_sub_pd(_mm256_castsi256_pd(_mm256_or_si256(_mm256_srli_epi64(u, 32), two52_bits)), two52);
  return _mm256_add_pd(_mm256_mul_pd(high, _mm256_set1_pd(0x1p32)), low);
}

}  // namespace

std::size_t standard_normal_rectangles(const std::uint64_t* keys, std::uint64_t counter,
                                       double* out, std::size_t n, std::uint32_t* redo,
                                       std::size_t& redo_count) {
  using namespace normal_tables;
  const __m256i count = _mm256_set1_epi64x(static_cast<long long>(counter));
  const __m256i sign_bit = _mm256_set1_epi64x(0x100);
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    const __m256i key = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(keys + k));
    const __m256i bits = splitmix64(_mm256_xor_si256(key, count));  // the draw's first word
    const __m256i layer = _mm256_and_si256(bits, _mm256_set1_epi64x(0xff));
    const __m256d width = _mm256_i64gather_pd(kWidth, layer, 8);
    const __m256d next_width = _mm256_i64gather_pd(kWidth + 1, layer, 8);
    // x = (bits >> 11) 2^-53 width, in the scalar code's order.
    const __m256d x = _mm256_mul_pd(
        _mm256_mul_pd(to_double(_mm256_srli_epi64(bits, 11)), _mm256_set1_pd(0x1p-53)), width);
    const __m256d negative =
        _mm256_castsi256_pd(_mm256_cmpeq_epi64(_mm256_and_si256(bits, sign_bit), sign_bit));
    const __m256d sign = _mm256_blendv_pd(_mm256_set1_pd(1.0), _mm256_set1_pd(-1.0), negative);
    const __m256d inside = _mm256_cmp_pd(x, next_width, _CMP_LT_OQ);
    _mm256_storeu_pd(out + k, _mm256_blendv_pd(_mm256_set1_pd(NAN), _mm256_mul_pd(sign, x), inside));
    // About one draw in a hundred misses its rectangle: list the lanes, lowest first.
    for (unsigned missed = ~static_cast<unsigned>(_mm256_movemask_pd(inside)) & 0xfu; missed != 0;
         missed &= missed - 1)
      redo[redo_count++] = static_cast<std::uint32_t>(k) + static_cast<std::uint32_t>(__builtin_ctz(missed));
  }
  return k;
}

}  // namespace sidestep::avx2
