// The ziggurat behind the heading noise (core/rng.h): its tables are the layers
// they claim to be, and its draws are standard normal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/angles.h"
#include "core/normal_batch.h"
#include "core/normal_tables.h"
#include "core/rng.h"

namespace {

using namespace sidestep;
namespace nt = sidestep::normal_tables;

double density(double x) { return std::exp(-0.5 * x * x); }

TEST(Normal, EveryLayerHasTheSameArea) {
  const double r = nt::kTailStart, v = nt::kLayerArea;
  const double tail = std::sqrt(kPi / 2.0) * std::erfc(r / std::sqrt(2.0));
  EXPECT_NEAR(r * density(r) + tail, v, 1e-15);  // the base strip and the tail
  EXPECT_DOUBLE_EQ(nt::kWidth[0] * density(r), v);
  EXPECT_EQ(nt::kWidth[1], r);
  EXPECT_EQ(nt::kWidth[256], 0.0);
  EXPECT_EQ(nt::kDensity[256], 1.0);
  for (int i = 1; i < 256; ++i) {
    EXPECT_LT(nt::kWidth[i + 1], nt::kWidth[i]) << i;
    EXPECT_NEAR(nt::kDensity[i], density(nt::kWidth[i]), 1e-15) << i;
    EXPECT_NEAR(nt::kWidth[i] * (nt::kDensity[i + 1] - nt::kDensity[i]), v, 1e-14) << i;
  }
}

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

TEST(Normal, DrawsAreStandardNormal) {
  constexpr int kDraws = 2'000'000;
  const std::uint64_t key = stream_key(7, 3);
  std::vector<double> x(kDraws);
  double sum = 0.0, sum2 = 0.0, sum4 = 0.0;
  int beyond_tail = 0, beyond_4_5 = 0;
  for (int n = 0; n < kDraws; ++n) {
    x[n] = standard_normal(key, static_cast<std::uint64_t>(n));
    sum += x[n], sum2 += x[n] * x[n], sum4 += x[n] * x[n] * x[n] * x[n];
    beyond_tail += std::abs(x[n]) > nt::kTailStart;
    beyond_4_5 += std::abs(x[n]) > 4.5;
  }
  EXPECT_NEAR(sum / kDraws, 0.0, 5.0 / std::sqrt(kDraws));
  EXPECT_NEAR(sum2 / kDraws, 1.0, 5.0 * std::sqrt(2.0 / kDraws));
  EXPECT_NEAR(sum4 / kDraws, 3.0, 5.0 * std::sqrt(96.0 / kDraws));
  // The tail and the wedges are the rare branches: their frequencies must be right too.
  const double p_tail = 2.0 * (1.0 - normal_cdf(nt::kTailStart));
  EXPECT_NEAR(beyond_tail, kDraws * p_tail, 5.0 * std::sqrt(kDraws * p_tail));
  const double p_4_5 = 2.0 * (1.0 - normal_cdf(4.5));
  EXPECT_NEAR(beyond_4_5, kDraws * p_4_5, 5.0 * std::sqrt(kDraws * p_4_5) + 1.0);
  // Kolmogorov-Smirnov: 1.95 / sqrt(n) is the 0.1 % critical value.
  std::sort(x.begin(), x.end());
  double ks = 0.0;
  for (int n = 0; n < kDraws; n += 7) {
    const double f = normal_cdf(x[n]);
    ks = std::max({ks, std::abs(f - static_cast<double>(n) / kDraws),
                   std::abs(f - static_cast<double>(n + 1) / kDraws)});
  }
  EXPECT_LT(ks, 1.95 / std::sqrt(kDraws));
}

TEST(Normal, SymmetricAndIndependentOfOtherStreams) {
  const std::uint64_t a = stream_key(1, 0), b = stream_key(1, 1);
  int negative = 0, same = 0;
  for (std::uint64_t n = 0; n < 100'000; ++n) {
    negative += standard_normal(a, n) < 0.0;
    same += standard_normal(a, n) == standard_normal(b, n);
    EXPECT_EQ(standard_normal(a, n), standard_normal(a, n));  // a function of (key, counter)
  }
  EXPECT_NEAR(negative, 50'000, 5.0 * std::sqrt(25'000.0));
  EXPECT_EQ(same, 0);
}

// The step draws every aircraft's noise in one batch (AVX2 lanes for the rectangle test,
// the scalar code for the wedges and the tail): the same bits as standard_normal for
// every stream, counter and batch length, the slow draws included.
TEST(Normal, BatchEqualsTheScalarDrawBitForBit) {
  std::vector<std::uint64_t> keys(4099);
  for (std::size_t i = 0; i < keys.size(); ++i) keys[i] = stream_key(7, i);
  std::vector<double> out(keys.size());
  int slow = 0;  // draws outside their layer's rectangle, checked too
  for (std::uint64_t counter : {0ULL, 1ULL, 12345ULL, 0xffffffffffffffffULL}) {
    batch_standard_normal(keys.data(), counter, out.data(), keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
      const double want = standard_normal(keys[i], counter);
      ASSERT_EQ(std::signbit(out[i]), std::signbit(want)) << "stream " << i;
      ASSERT_EQ(out[i], want) << "stream " << i << ", counter " << counter;
      const std::uint64_t bits = splitmix64(keys[i] ^ counter);
      const std::size_t layer = bits & 0xff;
      slow += static_cast<double>(bits >> 11) * 0x1p-53 * nt::kWidth[layer] >= nt::kWidth[layer + 1];
    }
  }
  EXPECT_GT(slow, 100);  // 244 of the 16,396 (1.5 %)
  for (std::size_t n = 0; n <= 9; ++n) {  // partial vectors at every offset
    for (std::size_t offset = 0; offset < 4; ++offset) {
      batch_standard_normal(keys.data() + offset, 99, out.data(), n);
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(out[i], standard_normal(keys[offset + i], 99));
    }
  }
}

}  // namespace
