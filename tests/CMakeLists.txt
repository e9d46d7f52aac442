add_executable(sidestep_tests
  test_editor.cpp
  test_filter.cpp
)
target_link_libraries(sidestep_tests PRIVATE sidestep_core sidestep_render sidestep_warnings GTest::gtest_main)
# The end-to-end tests run the executables: build them with the tests.
add_dependencies(sidestep_tests sidestep sidestep-editor)
target_compile_definitions(sidestep_tests PRIVATE
  SIDESTEP_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios"
  SIDESTEP_BIN="${CMAKE_BINARY_DIR}/bin")
include(GoogleTest)
gtest_discover_tests(sidestep_tests DISCOVERY_TIMEOUT 60)
add_subdirectory(bench)
