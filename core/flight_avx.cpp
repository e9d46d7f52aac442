// Compiled with -mavx. Uses intrinsics, plain loops and core/avx_lanes.h only: an inline
// function from a header shared with other files, compiled here, could be picked by the
// linker for non-AVX callers (so wrap() and std::clamp are spelled out in avx_lanes.h).
#include "flight_avx.h"

#include "avx_lanes.h"

namespace sidestep::avx {

using lanes::clamp;
using lanes::select;
using lanes::wrap;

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
    const __m256d moving = lanes::zero_flags(arrived + k);
    _mm256_storeu_pd(heading + k, select(_mm256_andnot_pd(slow, moving), h, previous));
    lanes::list_lanes(_mm256_and_pd(slow, moving), k, redo, redo_count);
  }
  return k;
}

std::size_t fly(const Flight& f, const FlyArrays& a, double arrival_at, std::size_t n) {
  const __m256d dt = _mm256_set1_pd(f.dt), tolerance2 = _mm256_set1_pd(f.goal_tolerance2);
  // The arrays' addresses in locals: a byte store (arrived) may alias a's members, which
  // the compiler would then read again on every iteration.
  const double *sin_heading = a.sin_heading, *cos_heading = a.cos_heading, *speed = a.speed;
  const double *target_x = a.target_x, *target_y = a.target_y;
  double *x = a.x, *y = a.y, *vx = a.vx, *vy = a.vy, *arrival_time = a.arrival_time;
  std::uint8_t* const arrived = a.arrived;
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    const __m256d moving = lanes::zero_flags(arrived + k);
    const __m256d v = _mm256_loadu_pd(speed + k);
    const __m256d vx1 = _mm256_mul_pd(v, _mm256_loadu_pd(cos_heading + k));
    const __m256d vy1 = _mm256_mul_pd(v, _mm256_loadu_pd(sin_heading + k));
    const __m256d x0 = _mm256_loadu_pd(x + k), y0 = _mm256_loadu_pd(y + k);
    const __m256d x1 = _mm256_add_pd(x0, _mm256_mul_pd(dt, vx1));
    const __m256d y1 = _mm256_add_pd(y0, _mm256_mul_pd(dt, vy1));
    const __m256d gx = _mm256_sub_pd(_mm256_loadu_pd(target_x + k), x1);
    const __m256d gy = _mm256_sub_pd(_mm256_loadu_pd(target_y + k), y1);
    const __m256d g2 = _mm256_add_pd(_mm256_mul_pd(gx, gx), _mm256_mul_pd(gy, gy));
    _mm256_storeu_pd(vx + k, select(moving, vx1, _mm256_loadu_pd(vx + k)));
    _mm256_storeu_pd(vy + k, select(moving, vy1, _mm256_loadu_pd(vy + k)));
    _mm256_storeu_pd(x + k, select(moving, x1, x0));
    _mm256_storeu_pd(y + k, select(moving, y1, y0));
    const __m256d arrives = _mm256_and_pd(moving, _mm256_cmp_pd(g2, tolerance2, _CMP_LE_OQ));
    for (int bits = _mm256_movemask_pd(arrives); bits != 0; bits &= bits - 1) {
      const std::size_t q = k + static_cast<std::size_t>(__builtin_ctz(bits));
      arrived[q] = 1, arrival_time[q] = arrival_at;
    }
  }
  return k;
}

}  // namespace sidestep::avx
