// Compiled with -mavx. Intrinsics, plain loops, member stores and core/avx_lanes.h only
// (see core/flight_avx.cpp): no inline function of the headers is called here.
#include "pair_geometry_avx.h"

#include "avx_lanes.h"

namespace sidestep::avx {

using lanes::clamp;
using lanes::select;

namespace {

// a[index[0]], ..., a[index[3]] in four lanes.
__m256d gather(const double* a, const std::size_t* index) {
  return _mm256_setr_pd(a[index[0]], a[index[1]], a[index[2]], a[index[3]]);
}

// half_width_cos (core/safety_filter.h): clamp(d > 0 ? alpha h / (4 v d) : -1, -1, 1).
__m256d half_width_cos(__m256d distance, __m256d h, __m256d speed, __m256d alpha) {
  const __m256d one = _mm256_set1_pd(1.0), minus_one = _mm256_set1_pd(-1.0);
  const __m256d c = _mm256_div_pd(_mm256_mul_pd(alpha, h),
                                  _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(4.0), speed), distance));
  const __m256d some = _mm256_cmp_pd(distance, _mm256_setzero_pd(), _CMP_GT_OQ);
  return clamp(select(some, c, minus_one), minus_one, one);
}

}  // namespace

std::size_t pair_geometry(const PairGeometryInput& in, PairBlock& blk, AircraftPair* aircraft,
                          PairCommand* command, std::size_t n, bool& speeds_differ,
                          std::uint32_t* redo, std::size_t& redo_count) {
  const __m256d radius2 = _mm256_set1_pd(in.radius2), alpha = _mm256_set1_pd(in.alpha);
  const __m256d eps = _mm256_set1_pd(in.eps), zero = _mm256_setzero_pd();
  int differ = 0;
  redo_count = 0;
  std::size_t q = 0;
  for (; q + 4 <= n; q += 4) {
    std::size_t i[4], j[4], first[4], second[4], k[4];
    bool flip[4];
    for (std::size_t l = 0; l < 4; ++l) {
      i[l] = static_cast<std::size_t>(in.ends[q + l].first);
      j[l] = static_cast<std::size_t>(in.ends[q + l].second);
      flip[l] = in.flipped != nullptr && in.flipped[q + l] != 0;
      first[l] = flip[l] ? j[l] : i[l], second[l] = flip[l] ? i[l] : j[l];
      k[l] = in.pair_k != nullptr ? in.pair_k[q + l] : in.first_k + q + l;
    }
    const __m256d vi = gather(in.speed, i), vj = gather(in.speed, j);
    const __m256d rx = _mm256_loadu_pd(blk.dx + q), ry = _mm256_loadu_pd(blk.dy + q);
    const __m256d bearing = _mm256_loadu_pd(blk.bearing + q);
    __m256d slow = zero;
    const __m256d opposite = lanes::wrap(_mm256_add_pd(bearing, _mm256_set1_pd(lanes::kPi)), slow);
    const __m256d rvx = _mm256_sub_pd(gather(in.vx, second), gather(in.vx, first));
    const __m256d rvy = _mm256_sub_pd(gather(in.vy, second), gather(in.vy, first));
    const __m256d d2 = _mm256_add_pd(_mm256_mul_pd(rx, rx), _mm256_mul_pd(ry, ry));
    const __m256d dist = _mm256_sqrt_pd(d2), h = _mm256_sub_pd(d2, radius2);  // E4
    const __m256d turning = _mm256_div_pd(_mm256_sub_pd(_mm256_mul_pd(rx, rvy), _mm256_mul_pd(ry, rvx)), d2);
    const __m256d rate = select(_mm256_cmp_pd(d2, zero, _CMP_GT_OQ), turning, zero);  // E7
    const __m256d width_i = half_width_cos(dist, h, vi, alpha);
    const __m256d same_speed = _mm256_cmp_pd(vj, vi, _CMP_EQ_OQ);
    const __m256d width_j = select(same_speed, width_i, half_width_cos(dist, h, vj, alpha));
    _mm256_storeu_pd(blk.barrier_h + q, h);
    _mm256_storeu_pd(blk.half_width_i + q, width_i);
    _mm256_storeu_pd(blk.half_width_j + q, width_j);
    _mm256_storeu_pd(blk.heading_gap_cos + q,
                     _mm256_sub_pd(gather(in.heading, first), gather(in.heading, second)));
    _mm256_storeu_pd(blk.rate_ratio_tanh + q, _mm256_div_pd(rate, eps));
    differ |= _mm256_movemask_pd(same_speed) ^ 0xf;  // vj != vi, NaN included
    alignas(32) double distance_l[4], rate_l[4], bearing_l[4], opposite_l[4];
    _mm256_store_pd(distance_l, dist), _mm256_store_pd(rate_l, rate);
    _mm256_store_pd(bearing_l, bearing), _mm256_store_pd(opposite_l, opposite);
    for (std::size_t l = 0; l < 4; ++l) {
      aircraft[k[l]].first = static_cast<int>(i[l]), aircraft[k[l]].second = static_cast<int>(j[l]);
      PairCommand& cmd = command[k[l]];
      cmd.distance = distance_l[l];
      cmd.bearing_rate = rate_l[l];
      cmd.arc[0].bearing = flip[l] ? opposite_l[l] : bearing_l[l];
      cmd.arc[1].bearing = flip[l] ? bearing_l[l] : opposite_l[l];
    }
    lanes::list_lanes(slow, q, redo, redo_count);
  }
  speeds_differ = speeds_differ || differ != 0;
  return q;
}

}  // namespace sidestep::avx
