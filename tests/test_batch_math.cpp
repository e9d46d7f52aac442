// The batched atan2, sincos, cos, acos, tanh and normalisation behind the step (core/batch_math.h): accurate to the
// documented 3.5 ulp, and the same bits whatever the batch length, the offset into the
// arrays or the CPU path, which thread-count and aircraft-order independence rely on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <sleef.h>

#include "core/angles.h"
#include "core/batch_math.h"
#include "core/batch_math_avx.h"
#include "core/cpu_lanes.h"
#include "core/rng.h"

namespace {

using namespace sidestep;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// |a - exact| in units of the last place of exact.
double ulps(double a, long double exact) {
  const double e = static_cast<double>(exact);
  const double ulp = std::nextafter(std::abs(e), INFINITY) - std::abs(e);
  return static_cast<double>(std::abs(static_cast<long double>(a) - exact) / ulp);
}

struct Inputs {
  std::vector<double> y, x;
};

// Coordinates from 1e-9 m to 1e6 m, both signs, plus axis points and zeros.
Inputs inputs(std::size_t n) {
  Inputs in;
  const std::uint64_t key = stream_key(11, 0);
  for (std::size_t k = 0; k < n; ++k) {
    const double scale = std::pow(10.0, -9.0 + 15.0 * unit_uniform(splitmix64(key ^ (3 * k))));
    in.y.push_back(scale * (2.0 * unit_uniform(splitmix64(key ^ (3 * k + 1))) - 1.0));
    in.x.push_back(scale * (2.0 * unit_uniform(splitmix64(key ^ (3 * k + 2))) - 1.0));
    if (k % 97 == 0) in.y.back() = 0.0;
    if (k % 89 == 0) in.x.back() = 0.0;
  }
  return in;
}

TEST(BatchMath, Atan2IsWithinThreeAndAHalfUlp) {
  const Inputs in = inputs(200'000);
  std::vector<double> out(in.y.size());
  batch_atan2(in.y.data(), in.x.data(), out.data(), out.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (in.y[k] == 0.0 && in.x[k] == 0.0) continue;
    worst = std::max(worst, ulps(out[k], atan2l(in.y[k], in.x[k])));
  }
  EXPECT_LE(worst, 3.5);
  EXPECT_GT(worst, 0.0);
}

TEST(BatchMath, SinCosIsWithinThreeAndAHalfUlpOnHeadings) {
  const std::size_t n = 200'000;
  std::vector<double> a(n), s(n), c(n);
  for (std::size_t k = 0; k < n; ++k)  // headings: [-pi, pi), and some wider
    a[k] = (k % 10 == 0 ? 8.0 : 1.0) * kPi * (2.0 * unit_uniform(splitmix64(k)) - 1.0);
  batch_sincos(a.data(), s.data(), c.data(), n);
  double worst = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    // Away from the zeros, where an ulp of the result is meaningless for a heading.
    if (std::abs(sinl(a[k])) > 1e-3) worst = std::max(worst, ulps(s[k], sinl(a[k])));
    if (std::abs(cosl(a[k])) > 1e-3) worst = std::max(worst, ulps(c[k], cosl(a[k])));
    EXPECT_LE(std::abs(s[k] - sinl(a[k])), 4e-16) << a[k];
    EXPECT_LE(std::abs(c[k] - cosl(a[k])), 4e-16) << a[k];
  }
  EXPECT_LE(worst, 3.5);
}

// Every split of an array into batches, every offset and one element at a time agree.
TEST(BatchMath, SameBitsForEveryLengthAndOffset) {
  const Inputs in = inputs(1'000);
  const std::size_t n = in.y.size();
  std::vector<double> whole(n), s_whole(n), c_whole(n);
  batch_atan2(in.y.data(), in.x.data(), whole.data(), n);
  batch_sincos(in.x.data(), s_whole.data(), c_whole.data(), n);
  for (std::size_t piece : {1, 2, 3, 5, 7, 64}) {
    std::vector<double> part(n), s_part(n), c_part(n);
    for (std::size_t b = 0; b < n; b += piece) {
      const std::size_t len = std::min(piece, n - b);
      batch_atan2(&in.y[b], &in.x[b], &part[b], len);
      batch_sincos(&in.x[b], &s_part[b], &c_part[b], len);
    }
    for (std::size_t k = 0; k < n; ++k) {
      ASSERT_TRUE(same_bits(part[k], whole[k])) << "piece " << piece << " element " << k;
      ASSERT_TRUE(same_bits(s_part[k], s_whole[k]) && same_bits(c_part[k], c_whole[k]))
          << "piece " << piece << " element " << k;
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    ASSERT_TRUE(same_bits(batch_atan2_one(in.y[k], in.x[k]), whole[k])) << k;
    ASSERT_TRUE(same_bits(batch_sincos_one(in.x[k]).sin, s_whole[k])) << k;
  }
}

// The normalisation (four lanes with AVX, two without) against the plain scalar formula, bit for bit, for every
// length and offset: both lanes and the odd last element, zeros, NaN, tiny offsets
// (whose squares underflow the same way in both) and large ones.
TEST(BatchMath, NormaliseGivesTheScalarBitsForEveryLengthAndOffset) {
  Inputs in = inputs(1'000);
  in.x[3] = in.y[3] = 0.0, in.x[4] = -0.0, in.y[4] = 0.0;
  in.x[5] = NAN, in.y[6] = NAN, in.x[7] = 1e150, in.y[7] = 0.0, in.y[8] = -1e-200, in.x[8] = 3e-200;
  const std::size_t n = in.x.size();
  std::vector<double> ux(n), uy(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double len = std::sqrt(in.x[k] * in.x[k] + in.y[k] * in.y[k]);
    ux[k] = len > 0.0 ? in.x[k] / len : 0.0;
    uy[k] = len > 0.0 ? in.y[k] / len : 0.0;
  }
  for (std::size_t piece : {1, 2, 3, 5, 64, 1000}) {
    for (std::size_t offset : {0, 1}) {
      std::vector<double> x = in.x, y = in.y;
      for (std::size_t b = offset; b < n; b += piece)
        batch_normalise(&x[b], &y[b], std::min(piece, n - b));
      for (std::size_t k = offset; k < n; ++k)
        ASSERT_TRUE(same_bits(x[k], ux[k]) && same_bits(y[k], uy[k]))
            << "piece " << piece << " offset " << offset << " element " << k;
    }
  }
  EXPECT_TRUE(same_bits(ux[3], 0.0) && same_bits(uy[5], 0.0));  // zero length, NaN: +0
  EXPECT_EQ(ux[7], 1.0);  // (1e150, 0): its square still fits
}

#if defined(__x86_64__)
// The AVX path (when the CPU has it) against the one-element path, which is SLEEF's
// scalar code: the lanes must give the scalar bits.
TEST(BatchMath, AvxLanesEqualTheScalarCode) {
  if (!cpu_runs_avx()) GTEST_SKIP() << "no AVX on this CPU";
  const Inputs in = inputs(4'000);
  const std::size_t n = in.y.size();
  std::vector<double> out(n), s(n), c(n);
  ASSERT_EQ(avx::atan2(in.y.data(), in.x.data(), out.data(), n), n);
  ASSERT_EQ(avx::sincos(in.x.data(), s.data(), c.data(), n), n);
  for (std::size_t k = 0; k < n; ++k) {
    double one = 0.0, s1 = 0.0, c1 = 0.0;
    batch_atan2(&in.y[k], &in.x[k], &one, 1);  // shorter than a vector: the scalar code
    batch_sincos(&in.x[k], &s1, &c1, 1);
    ASSERT_TRUE(same_bits(out[k], one) && same_bits(s[k], s1) && same_bits(c[k], c1)) << k;
  }
}
#endif

// The one-argument functions, each with its inputs: cos on heading gaps (to 2 turns),
// acos on [-1, 1] (the half-widths' cosines, ends included), tanh on beta_dot / eps.
struct Unary {
  const char* name;
  void (*batch)(const double*, double*, std::size_t);
  long double (*exact)(long double);
  std::vector<double> inputs;
};

std::vector<double> spread(std::size_t n, double low, double high) {
  std::vector<double> v(n);
  for (std::size_t k = 0; k < n; ++k) v[k] = low + (high - low) * unit_uniform(splitmix64(k + 7));
  v[0] = low, v[1] = high, v[2] = 0.0, v[3] = -0.0;
  return v;
}

std::vector<Unary> unaries(std::size_t n) {
  return {{"cos", batch_cos, [](long double a) { return cosl(a); }, spread(n, -4.0 * kPi, 4.0 * kPi)},
          {"acos", batch_acos, [](long double a) { return acosl(a); }, spread(n, -1.0, 1.0)},
          {"tanh", batch_tanh, [](long double a) { return tanhl(a); }, spread(n, -25.0, 25.0)}};
}

TEST(BatchMath, CosAcosTanhAreWithinThreeAndAHalfUlp) {
  for (const Unary& f : unaries(200'000)) {
    std::vector<double> out(f.inputs.size());
    f.batch(f.inputs.data(), out.data(), out.size());
    double worst = 0.0;
    for (std::size_t k = 0; k < out.size(); ++k) {
      const long double exact = f.exact(f.inputs[k]);
      // Away from cos's zeros, where an ulp of the result is meaningless for a weight.
      if (std::abs(exact) > 1e-3L) worst = std::max(worst, ulps(out[k], exact));
      else EXPECT_LE(std::abs(out[k] - exact), 5e-16L) << f.name << " " << f.inputs[k];
    }
    EXPECT_LE(worst, 3.5) << f.name;
    EXPECT_GT(worst, 0.0) << f.name;
  }
}

// An arc of half-width acos(1) is empty (the filter skips it): exactly 0, not a hair.
TEST(BatchMath, SpecialValuesTheStepReliesOn) {
  EXPECT_EQ(batch_acos_one(1.0), 0.0);
  EXPECT_FALSE(std::signbit(batch_acos_one(1.0)));
  EXPECT_NEAR(batch_acos_one(-1.0), kPi, 1e-15);
  EXPECT_TRUE(std::isnan(batch_acos_one(NAN)));
  EXPECT_EQ(batch_cos_one(0.0), 1.0);
  EXPECT_TRUE(std::signbit(batch_tanh_one(-0.0)));
  EXPECT_EQ(batch_tanh_one(40.0), 1.0);
  EXPECT_EQ(batch_tanh_one(-40.0), -1.0);
  EXPECT_EQ(batch_tanh_one(INFINITY), 1.0);
  EXPECT_EQ(batch_tanh_one(-INFINITY), -1.0);
  EXPECT_TRUE(std::isnan(batch_tanh_one(NAN)));
  for (double x : {1e-300, 1e-8, 0.3, 0.55, 2.0, 19.0}) EXPECT_EQ(batch_tanh_one(-x), -batch_tanh_one(x)) << x;
}

// SLEEF's portable C code (the path of CPUs without SSE2 or AVX), one element at a time.
double scalar_code(const char* name, double x) {
  const std::string f = name;
  return f == "cos" ? Sleef_cosd1_u35purec(x) : f == "acos" ? Sleef_acosd1_u35purec(x) : Sleef_tanhd1_u35purec(x);
}

// Every split into batches (AVX, SSE2 and one-lane tails), in place or not, gives the
// bits of SLEEF's portable scalar code.
TEST(BatchMath, CosAcosTanhSameBitsForEveryLengthOffsetAndPath) {
  for (const Unary& f : unaries(1'000)) {
    const std::size_t n = f.inputs.size();
    std::vector<double> whole(n);
    f.batch(f.inputs.data(), whole.data(), n);
    for (std::size_t k = 0; k < n; ++k)
      ASSERT_TRUE(same_bits(whole[k], scalar_code(f.name, f.inputs[k]))) << f.name << " element " << k;
    for (std::size_t piece : {1, 2, 3, 5, 7, 64}) {
      std::vector<double> part = f.inputs;  // in place
      for (std::size_t b = 0; b < n; b += piece)
        f.batch(&part[b], &part[b], std::min(piece, n - b));
      for (std::size_t k = 0; k < n; ++k)
        ASSERT_TRUE(same_bits(part[k], whole[k])) << f.name << " piece " << piece << " element " << k;
    }
  }
#if defined(__x86_64__)
  if (!cpu_runs_avx()) GTEST_SKIP() << "no AVX on this CPU";
  std::size_t (*const lanes[])(const double*, double*, std::size_t) = {avx::cos, avx::acos, avx::tanh};
  const std::vector<Unary> fs = unaries(4'000);
  for (std::size_t f = 0; f < fs.size(); ++f) {
    const std::vector<double>& in = fs[f].inputs;
    std::vector<double> out(in.size());
    ASSERT_EQ(lanes[f](in.data(), out.data(), in.size()), in.size());
    for (std::size_t k = 0; k < in.size(); ++k) {
      double one = in[k];
      fs[f].batch(&one, &one, 1);  // shorter than a vector: the scalar code
      ASSERT_TRUE(same_bits(out[k], one)) << fs[f].name << " " << k;
    }
  }
#endif
}

// exp and log of one value (the noise's wedges and tail, the low-pass gain, the heading
// decay) within 1 ulp, with the exact ends.
TEST(BatchMath, PortableExpAndLogAreWithinOneUlp) {
  double worst_exp = 0.0, worst_log = 0.0;
  for (int k = 0; k < 200'000; ++k) {
    const double u = unit_uniform(splitmix64(static_cast<std::uint64_t>(k) + 99));
    const double x = -40.0 * u;  // exp(-x^2/2) and exp(-dt/tau): arguments <= 0
    worst_exp = std::max(worst_exp, ulps(portable_exp(x), expl(x)));
    if (u > 0.0) worst_log = std::max(worst_log, ulps(portable_log(u), logl(u)));
  }
  EXPECT_LE(worst_exp, 1.0);
  EXPECT_LE(worst_log, 1.0);
  EXPECT_EQ(portable_exp(0.0), 1.0);
  EXPECT_EQ(portable_exp(-INFINITY), 0.0);
  EXPECT_EQ(portable_log(1.0), 0.0);
}

}  // namespace
