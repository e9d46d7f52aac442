#pragma once
// Stage 3's geometry of a block of pairs (pair_geometry in core/simulation.cpp), four
// pairs at a time: compiled with -mavx in its own file, called only on CPUs that have
// AVX, with the scalar code's bits (no FMA: AVX has none).
#include <cstddef>
#include <cstdint>

#include "step_output.h"
#include "step_scratch.h"

namespace sidestep::avx {

// What pair_geometry reads besides the block's own arrays.
struct PairGeometryInput {
  const AircraftPair* ends;     // the block's pairs (i, j), ends[q] for q < n
  const std::uint8_t* flipped;  // per pair: 1 when the geometry runs from j to i; null: none
  const std::size_t* pair_k;    // per pair: its k; null: first_k + q
  std::size_t first_k;
  const double *vx, *vy;        // m/s, per aircraft, the state before the step
  const double* heading;        // rad
  const double* speed;          // m/s
  double radius2;               // m^2, the separation radius squared
  double alpha;                 // 1/s, the CBF gain
  double eps;                   // rad/s, Def. 1's threshold on beta_dot
};

// pair_geometry for the block's first 4 floor(n / 4) pairs, from blk.dx, blk.dy and
// blk.bearing: writes what the scalar code writes (aircraft[k] and command[k]'s
// distance, bearing rate and bearings, and the block's barrier_h, half_width_i,
// half_width_j, heading_gap_cos and rate_ratio_tanh);
// sets speeds_differ if some pair's two speeds differ. A pair whose bearing falls outside
// wrap()'s fast range (NaN) is listed in redo[0, redo_count) for the caller to compute
// with the scalar code; redo holds n. Returns how many pairs it did.
std::size_t pair_geometry(const PairGeometryInput& in, PairBlock& blk, AircraftPair* aircraft,
                          PairCommand* command, std::size_t n, bool& speeds_differ,
                          std::uint32_t* redo, std::size_t& redo_count);

}  // namespace sidestep::avx
