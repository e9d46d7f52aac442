#pragma once
// Shared by the tests: load a shipped scenario or fail the test; the error of a bad one.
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

// The error of scenario text that must not load (named "bad.toml" in the message).
inline std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const ScenarioLoad load = parse_scenario(text, "bad.toml", overrides);
  EXPECT_FALSE(load.ok()) << "expected an error for:\n" << text;
  return load.error;
}

}  // namespace sidestep::testing
