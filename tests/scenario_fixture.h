#pragma once
// Shared by the tests: load a shipped scenario or fail the test.
#include <gtest/gtest.h>

#include <string>

#include "core/scenario_io.h"

namespace sidestep::testing {

inline Scenario shipped(const std::string& name, const std::vector<std::string>& overrides = {}) {
  const ScenarioLoad load =
      load_scenario_file(std::string(SIDESTEP_SCENARIOS) + "/" + name, overrides);
  EXPECT_TRUE(load.ok()) << load.error;
  return load.scenario;
}

}  // namespace sidestep::testing
