// The names at the ends of the opinion plot's lines: apart, inside the plot, near their
// lines (render/opinion_plot.h, spread_labels).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "render/opinion_plot.h"

namespace sidestep::render {
namespace {

void expect_laid_out(const std::vector<float>& wanted, const std::vector<float>& got, float lo,
                     float hi, float spacing) {
  ASSERT_EQ(got.size(), wanted.size());
  std::vector<std::size_t> order(got.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return wanted[a] < wanted[b]; });
  for (std::size_t k = 0; k < order.size(); ++k) {
    EXPECT_GE(got[order[k]], lo - 1e-4f);
    EXPECT_LE(got[order[k]], hi + 1e-4f);
    if (k > 0) {
      EXPECT_GE(got[order[k]] - got[order[k - 1]], spacing - 1e-4f) << "label " << k;
    }
  }
}

TEST(LabelLayout, LabelsThatFitStayWhereTheyAreWanted) {
  const std::vector<float> wanted{30.0f, 80.0f, 55.0f};
  EXPECT_EQ(spread_labels(wanted, 10.0f, 100.0f, 13.0f), wanted);
}

TEST(LabelLayout, CrowdedLabelsAreSpacedAndKeptInsideTheBox) {
  // Eight lines ending together at the bottom edge (the ring-8 figure's strip): before,
  // the names ran on below the plot into the legend.
  const std::vector<float> wanted(8, 95.0f);
  const std::vector<float> got = spread_labels(wanted, 0.0f, 100.0f, 12.0f);
  expect_laid_out(wanted, got, 0.0f, 100.0f, 12.0f);
  EXPECT_FLOAT_EQ(*std::max_element(got.begin(), got.end()), 100.0f);  // as low as allowed
}

TEST(LabelLayout, RandomCasesKeepEveryRule) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<float> y(-20.0f, 140.0f);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<float> wanted(1 + trial % 8);
    for (float& w : wanted) w = y(gen);
    const std::vector<float> got = spread_labels(wanted, 0.0f, 120.0f, 13.0f);
    expect_laid_out(wanted, got, 0.0f, 120.0f, 13.0f);
    if (wanted.size() == 1 && wanted[0] >= 0.0f && wanted[0] <= 120.0f) {
      EXPECT_EQ(got[0], wanted[0]);  // alone and inside the box: it stays
    }
  }
}

TEST(LabelLayout, TooManyForTheBoxAreNotDrawn) {
  EXPECT_TRUE(spread_labels(std::vector<float>(9, 50.0f), 0.0f, 100.0f, 13.0f).empty());
  EXPECT_TRUE(spread_labels({}, 0.0f, 100.0f, 13.0f).empty());
}

}  // namespace
}  // namespace sidestep::render
