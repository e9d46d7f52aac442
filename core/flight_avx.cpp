// Compiled with -mavx. Uses intrinsics and plain loops only: an inline function from a
// shared header compiled here could be picked by the linker for non-AVX callers (so
// wrap() and std::clamp are spelled out below, operation for operation).
#include "flight_avx.h"

#include <immintrin.h>

#include <cstring>

namespace sidestep::avx {

namespace {

constexpr double kPi = 3.14159265358979323846;  // angles.h's
constexpr double kTwoPi = 2.0 * kPi;

// All bits set in the lanes of aircraft not arrived (arrived[0, 4) == 0).
__m256d not_arrived(const std::uint8_t* arrived) {
  std::int32_t four = 0;
  std::memcpy(&four, arrived, sizeof four);
  const __m256d flags = _mm256_cvtepi32_pd(_mm_cvtepu8_epi32(_mm_cvtsi32_si128(four)));
  return _mm256_cmp_pd(flags, _mm256_setzero_pd(), _CMP_EQ_OQ);
}

// wrap()'s fast path in four lanes; a lane outside its range (or NaN) is set in `slow`.
__m256d wrap(__m256d a, __m256d& slow) {
  const __m256d shifted = _mm256_add_pd(a, _mm256_set1_pd(kPi));
  slow = _mm256_or_pd(slow, _mm256_cmp_pd(shifted, _mm256_set1_pd(-kTwoPi), _CMP_NGT_UQ));
  slow = _mm256_or_pd(slow, _mm256_cmp_pd(shifted, _mm256_set1_pd(2.0 * kTwoPi), _CMP_NLT_UQ));
  const __m256d below = _mm256_cmp_pd(shifted, _mm256_setzero_pd(), _CMP_LT_OQ);
  const __m256d above = _mm256_cmp_pd(shifted, _mm256_set1_pd(kTwoPi), _CMP_GE_OQ);
  __m256d turn = _mm256_blendv_pd(_mm256_setzero_pd(), _mm256_set1_pd(-kTwoPi), above);
  turn = _mm256_blendv_pd(turn, _mm256_set1_pd(kTwoPi), below);
  return _mm256_sub_pd(_mm256_add_pd(shifted, turn), _mm256_set1_pd(kPi));
}

// std::clamp(v, lo, hi) as libstdc++ computes it: min(max(v, lo), hi).
__m256d clamp(__m256d v, __m256d lo, __m256d hi) {
  const __m256d m = _mm256_blendv_pd(v, lo, _mm256_cmp_pd(v, lo, _CMP_LT_OQ));
  return _mm256_blendv_pd(m, hi, _mm256_cmp_pd(hi, m, _CMP_LT_OQ));
}

}  // namespace

std::size_t turn(const Flight& f, const double* safe, const double* noise,
                 const std::uint8_t* arrived, double* heading, std::size_t n, std::uint32_t* redo,
                 std::size_t& redo_count) {
  const __m256d decay = _mm256_set1_pd(f.decay), noise_std = _mm256_set1_pd(f.noise_std);
  const __m256d hi = _mm256_set1_pd(f.turn_limit), lo = _mm256_set1_pd(-f.turn_limit);
  const bool noisy = f.noise_std > 0.0;
  redo_count = 0;
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    const __m256d previous = _mm256_loadu_pd(heading + k), goal = _mm256_loadu_pd(safe + k);
    __m256d slow = _mm256_setzero_pd();
    __m256d h = goal;
    if (f.track) h = _mm256_add_pd(goal, _mm256_mul_pd(wrap(_mm256_sub_pd(previous, goal), slow), decay));
    if (f.limit) h = _mm256_add_pd(previous, clamp(wrap(_mm256_sub_pd(h, previous), slow), lo, hi));
    if (noisy) h = _mm256_add_pd(h, _mm256_mul_pd(noise_std, _mm256_loadu_pd(noise + k)));
    h = wrap(h, slow);
    const __m256d moving = not_arrived(arrived + k);
    _mm256_storeu_pd(heading + k, _mm256_blendv_pd(previous, h, _mm256_andnot_pd(slow, moving)));
    for (int bits = _mm256_movemask_pd(_mm256_and_pd(slow, moving)); bits != 0; bits &= bits - 1)
      redo[redo_count++] = static_cast<std::uint32_t>(k) + static_cast<std::uint32_t>(__builtin_ctz(bits));
  }
  return k;
}

std::size_t fly(const Flight& f, const FlyArrays& a, double arrival_at, std::size_t n) {
  const __m256d dt = _mm256_set1_pd(f.dt), tolerance2 = _mm256_set1_pd(f.goal_tolerance2);
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    const __m256d moving = not_arrived(a.arrived + k);
    const __m256d v = _mm256_loadu_pd(a.speed + k);
    const __m256d vx = _mm256_mul_pd(v, _mm256_loadu_pd(a.cos_heading + k));
    const __m256d vy = _mm256_mul_pd(v, _mm256_loadu_pd(a.sin_heading + k));
    const __m256d x0 = _mm256_loadu_pd(a.x + k), y0 = _mm256_loadu_pd(a.y + k);
    const __m256d x = _mm256_add_pd(x0, _mm256_mul_pd(dt, vx));
    const __m256d y = _mm256_add_pd(y0, _mm256_mul_pd(dt, vy));
    const __m256d gx = _mm256_sub_pd(_mm256_loadu_pd(a.target_x + k), x);
    const __m256d gy = _mm256_sub_pd(_mm256_loadu_pd(a.target_y + k), y);
    const __m256d g2 = _mm256_add_pd(_mm256_mul_pd(gx, gx), _mm256_mul_pd(gy, gy));
    _mm256_storeu_pd(a.vx + k, _mm256_blendv_pd(_mm256_loadu_pd(a.vx + k), vx, moving));
    _mm256_storeu_pd(a.vy + k, _mm256_blendv_pd(_mm256_loadu_pd(a.vy + k), vy, moving));
    _mm256_storeu_pd(a.x + k, _mm256_blendv_pd(x0, x, moving));
    _mm256_storeu_pd(a.y + k, _mm256_blendv_pd(y0, y, moving));
    const __m256d arrives = _mm256_and_pd(moving, _mm256_cmp_pd(g2, tolerance2, _CMP_LE_OQ));
    for (int bits = _mm256_movemask_pd(arrives); bits != 0; bits &= bits - 1) {
      const std::size_t q = k + static_cast<std::size_t>(__builtin_ctz(bits));
      a.arrived[q] = 1, a.arrival_time[q] = arrival_at;
    }
  }
  return k;
}

}  // namespace sidestep::avx
