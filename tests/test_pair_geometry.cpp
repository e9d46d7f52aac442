// Stage 3's geometry four pairs at a time (core/pair_geometry_avx.h) against the model
// written out, bit for bit: distance, h (E4), beta_dot (E7), both sides' bearings and
// their half-widths' cosines (E6), for pairs in file order and flipped (from j to i), with
// equal and different speeds, listed or consecutive; a NaN bearing is left to the scalar
// code. The step's golden hashes check the same through whole runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include "core/angles.h"
#include "core/batch_math.h"
#include "core/cpu_lanes.h"
#include "core/pair_geometry_avx.h"
#include "core/rng.h"
#include "core/safety_filter.h"

namespace {

using namespace sidestep;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Crowd {
  std::vector<double> x, y, vx, vy, heading, speed;
};

// 30 aircraft within 10 m; the first ten share one speed.
Crowd crowd(std::uint64_t seed) {
  Crowd c;
  const std::uint64_t key = stream_key(seed, 0);
  auto uniform = [&](std::uint64_t k) { return unit_uniform(splitmix64(key ^ k)); };
  for (std::uint64_t a = 0; a < 30; ++a) {
    c.x.push_back(10.0 * uniform(6 * a)), c.y.push_back(10.0 * uniform(6 * a + 1));
    c.heading.push_back(kPi * (2.0 * uniform(6 * a + 2) - 1.0));
    c.speed.push_back(a < 10 ? 1.0 : 0.5 + uniform(6 * a + 3));
    c.vx.push_back(c.speed.back() * std::cos(c.heading.back()));
    c.vy.push_back(c.speed.back() * std::sin(c.heading.back()));
  }
  return c;
}

TEST(PairGeometry, FourAtATimeGiveTheModelsBits) {
  if (!cpu_runs_avx()) GTEST_SKIP() << "no AVX on this CPU";
  const double radius = 1.0, alpha = 1.3, eps = 0.05;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Crowd c = crowd(seed);
    const bool reordered = seed % 2 == 0, listed = seed > 2;
    auto blk = std::make_unique<PairBlock>();
    std::vector<AircraftPair> ends;
    for (int i = 0; i < 30; ++i)
      for (int j = i + 1; j < 30 && ends.size() < 203; j += 3) ends.emplace_back(i, j);
    const std::size_t n = ends.size(), kb = 7;
    for (std::size_t q = 0; q < n; ++q) {
      const std::size_t i = static_cast<std::size_t>(ends[q].first), j = static_cast<std::size_t>(ends[q].second);
      blk->flipped[q] = reordered && q % 3 == 1 ? 1 : 0;
      const std::size_t first = blk->flipped[q] ? j : i, second = blk->flipped[q] ? i : j;
      blk->dx[q] = c.x[second] - c.x[first], blk->dy[q] = c.y[second] - c.y[first];
      blk->bearing[q] = batch_atan2_one(blk->dy[q], blk->dx[q]);
      blk->pair[q] = 2 * q + 1;
    }
    blk->bearing[5] = NAN;  // left to the scalar code
    const std::size_t slots = 2 * n + 8;
    std::vector<AircraftPair> aircraft(slots, {-1, -1});
    std::vector<PairCommand> command(slots);
    const avx::PairGeometryInput in{ends.data(), reordered ? blk->flipped : nullptr,
                                    listed ? blk->pair : nullptr, kb, c.vx.data(), c.vy.data(),
                                    c.heading.data(), c.speed.data(), radius * radius, alpha, eps};
    bool differ = false;
    std::uint32_t redo[PairBlock::kPairs];
    std::size_t redo_count = 0;
    const std::size_t done = avx::pair_geometry(in, *blk, aircraft.data(), command.data(), n,
                                                differ, redo, redo_count);
    ASSERT_EQ(done, n - n % 4);
    ASSERT_EQ(redo_count, 1u);
    EXPECT_EQ(redo[0], 5u);
    EXPECT_TRUE(differ);
    for (std::size_t q = 0; q < done; ++q) {
      if (q == 5) continue;
      const std::size_t k = listed ? blk->pair[q] : kb + q;
      const std::size_t i = static_cast<std::size_t>(ends[q].first), j = static_cast<std::size_t>(ends[q].second);
      const bool flipped = blk->flipped[q] != 0;
      const std::size_t first = flipped ? j : i, second = flipped ? i : j;
      const double rx = blk->dx[q], ry = blk->dy[q];
      const double rvx = c.vx[second] - c.vx[first], rvy = c.vy[second] - c.vy[first];
      const double d2 = rx * rx + ry * ry, h = d2 - radius * radius;
      const double rate = (rx * rvy - ry * rvx) / d2;
      const double there = blk->bearing[q], back = wrap(there + kPi);
      const PairCommand& cmd = command[k];
      ASSERT_EQ(aircraft[k], ends[q]) << "seed " << seed << " pair " << q;
      ASSERT_TRUE(same_bits(cmd.distance, std::sqrt(d2))) << "seed " << seed << " pair " << q;
      ASSERT_TRUE(same_bits(cmd.bearing_rate, rate)) << "seed " << seed << " pair " << q;
      ASSERT_TRUE(same_bits(cmd.arc[0].bearing, flipped ? back : there)) << "seed " << seed << " pair " << q;
      ASSERT_TRUE(same_bits(cmd.arc[1].bearing, flipped ? there : back)) << "seed " << seed << " pair " << q;
      ASSERT_TRUE(same_bits(blk->barrier_h[q], h));
      ASSERT_TRUE(same_bits(blk->half_width_i[q], half_width_cos(std::sqrt(d2), h, c.speed[i], alpha)));
      ASSERT_TRUE(same_bits(blk->half_width_j[q], half_width_cos(std::sqrt(d2), h, c.speed[j], alpha)));
      ASSERT_TRUE(same_bits(blk->heading_gap_cos[q], c.heading[first] - c.heading[second]));
      ASSERT_TRUE(same_bits(blk->rate_ratio_tanh[q], rate / eps));
    }
  }
}

// Only equal speeds: no pair's two speeds differ.
TEST(PairGeometry, EqualSpeedsDoNotDiffer) {
  if (!cpu_runs_avx()) GTEST_SKIP() << "no AVX on this CPU";
  Crowd c = crowd(9);
  std::fill(c.speed.begin(), c.speed.end(), 1.0);
  auto blk = std::make_unique<PairBlock>();
  std::vector<AircraftPair> ends;
  for (int i = 0; i < 8; ++i) ends.emplace_back(i, i + 1);
  for (std::size_t q = 0; q < ends.size(); ++q)
    blk->dx[q] = 1.0, blk->dy[q] = 2.0, blk->bearing[q] = batch_atan2_one(2.0, 1.0);
  std::vector<AircraftPair> aircraft(ends.size());
  std::vector<PairCommand> command(ends.size());
  const avx::PairGeometryInput in{ends.data(), nullptr, nullptr, 0, c.vx.data(), c.vy.data(),
                                  c.heading.data(), c.speed.data(), 1.0, 1.0, 0.05};
  bool differ = false;
  std::uint32_t redo[PairBlock::kPairs];
  std::size_t redo_count = 0;
  EXPECT_EQ(avx::pair_geometry(in, *blk, aircraft.data(), command.data(), ends.size(), differ,
                               redo, redo_count),
            ends.size());
  EXPECT_FALSE(differ);
  EXPECT_EQ(redo_count, 0u);
}

}  // namespace
