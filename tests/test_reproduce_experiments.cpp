// Pieces of `sidestep reproduce`'s experiments: map axes, the opinion transient, and
// results that do not depend on the thread count.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "options.h"
#include "reproduce/experiments.h"
#include "reproduce/opinion_transient.h"

namespace sidestep::app::repro {
namespace {

TEST(ReproduceExperiments, ABadMapAxisIsAUsageErrorNamingTheForm) {
  try {
    grid_axis("opinion.k1=1:2");
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_THAT(e.message, ::testing::HasSubstr("KEY=FROM:TO:COUNT"));
  }
  EXPECT_EQ(grid_axis("opinion.k1=0.5:4:8").count, 8);
}

// A two-aircraft trace from opinion samples, every step dt = 0.01 s.
Trace opinions(const std::vector<double>& z0, const std::vector<double>& z1, std::size_t blocking_from) {
  Trace t;
  t.z = {z0, z1}, t.u = {std::vector<double>(z0.size(), 20.0), std::vector<double>(z0.size(), 20.0)};
  t.mode.assign(2, std::vector<Mode>(z0.size(), Mode::cruising));
  for (std::size_t k = 0; k < z0.size(); ++k) {
    t.t.push_back(0.01 * k);
    if (k >= blocking_from) t.mode[0][k] = t.mode[1][k] = Mode::blocking;
  }
  return t;
}

TEST(ReproduceExperiments, TheTransientMeasuresHowLongOpposedOpinionsFlip) {
  std::vector<double> z0 = {0, 0, -0.2, 0.3, -0.4, 0.5, 0.6}, z1 = {0, 0, 0.2, -0.3, 0.4, 0.5, 0.6};
  z0.resize(200, 0.6), z1.resize(200, 0.5);  // then they agree for good
  const OpinionTransient t = opinion_transient(opinions(z0, z1, 1));
  ASSERT_TRUE(t.formed);
  EXPECT_DOUBLE_EQ(t.blocking_from[0], 0.01);
  EXPECT_DOUBLE_EQ(t.attention[1], 20.0);
  EXPECT_DOUBLE_EQ(t.first_opinion[0], -0.2);
  EXPECT_DOUBLE_EQ(t.first_opinion[1], 0.2);
  EXPECT_DOUBLE_EQ(t.opinion_from, 0.02);
  EXPECT_NEAR(t.disagreement, 0.03, 1e-12);  // from t = 0.02 until t = 0.05, the first agreeing step
  EXPECT_EQ(t.sign_changes, 3 + 2);          // z0: - + - +; z1: + - +
  const OpinionTransient none = opinion_transient(opinions(std::vector<double>(50, 0.0), std::vector<double>(50, 0.0), 50));
  EXPECT_FALSE(none.formed);
}

TEST(ReproduceExperiments, MapsAreTheSameOnOneThreadAndTwo) {
  Inputs in;
  in.scenarios = SIDESTEP_SCENARIOS, in.quick = true, in.threads = 1;
  const TargetMapResult one = target_map_experiment(in);
  in.threads = 2;
  const TargetMapResult two = target_map_experiment(in);
  EXPECT_EQ(one.blocking_cells, two.blocking_cells);
  EXPECT_EQ(one.best_saving.value, two.best_saving.value);
  EXPECT_EQ(one.worst_saving.value, two.worst_saving.value);
  EXPECT_EQ(one.longest_opinion_blocking.value, two.longest_opinion_blocking.value);
  EXPECT_GT(one.blocking_cells, 0);
}

}  // namespace
}  // namespace sidestep::app::repro
