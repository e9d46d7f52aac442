add_executable(sidestep_tests
  test_filter.cpp
  test_bifurcation.cpp
  test_chart.cpp
  test_param_map.cpp
  test_commands_repro.cpp
  test_sweep.cpp
)
target_link_libraries(sidestep_tests PRIVATE sidestep_core sidestep_chart sidestep_warnings GTest::gmock GTest::gtest_main
                      nlohmann_json::nlohmann_json)
target_compile_definitions(sidestep_tests PRIVATE
  SIDESTEP_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios"
  SIDESTEP_BIN="${CMAKE_BINARY_DIR}/bin")
include(GoogleTest)
gtest_discover_tests(sidestep_tests DISCOVERY_TIMEOUT 60)
add_subdirectory(bench)
