// tanh_by_exp (core/tanh_by_exp.h) against the exact tanh, on both branches.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/tanh_by_exp.h"

namespace {

using sidestep::tanh_by_exp;

TEST(TanhByExp, WithinTwoUlpOfTheExactValue) {
  double worst_small = 0.0, worst_large = 0.0;
  for (int k = -2'000'000; k <= 2'000'000; ++k) {
    const double x = 25.0 * k / 2'000'000.0;
    const long double exact = tanhl(x);
    const double e = static_cast<double>(exact);
    const double ulp = std::nextafter(std::abs(e), 2.0) - std::abs(e);
    const double err = static_cast<double>(std::abs(tanh_by_exp(x) - exact)) / ulp;
    double& worst = std::abs(x) < 0.55 ? worst_small : worst_large;
    worst = std::max(worst, err);
  }
  EXPECT_LE(worst_large, 2.1);  // the exp branch
  EXPECT_LE(worst_small, 2.1);  // std::tanh
  EXPECT_GT(worst_large, 0.0);
}

TEST(TanhByExp, OddAndSpecialValues) {
  for (double x : {0.3, 0.55, 0.7, 3.0, 19.0, 40.0, 400.0})
    EXPECT_EQ(tanh_by_exp(-x), -tanh_by_exp(x)) << x;
  EXPECT_TRUE(std::signbit(tanh_by_exp(-0.0)));
  EXPECT_FALSE(std::signbit(tanh_by_exp(0.0)));
  EXPECT_EQ(tanh_by_exp(std::numeric_limits<double>::infinity()), 1.0);
  EXPECT_EQ(tanh_by_exp(-std::numeric_limits<double>::infinity()), -1.0);
  EXPECT_EQ(tanh_by_exp(800.0), 1.0);  // exp overflows to inf: still 1
  EXPECT_TRUE(std::isnan(tanh_by_exp(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_LT(tanh_by_exp(0.5500000000000001), 1.0);
}

}  // namespace
