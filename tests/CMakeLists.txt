add_executable(sidestep_tests
  test_aircraft_order.cpp
  test_batch_math.cpp
  test_cpu_lanes.cpp
  test_bench_cli.cpp
  test_bifurcation.cpp
  test_bounded_recording.cpp
  test_bridged_spells.cpp
  test_broad_phase.cpp
  test_chart.cpp
  test_cli.cpp
  test_cli_outputs.cpp
  test_cli_messages.cpp
  test_crowds_cli.cpp
  test_free_end_lanes.cpp
  test_free_headings.cpp
  test_inspect_cli.cpp
  test_commands_repro.cpp
  test_crowd_metrics.cpp
  test_determinism.cpp
  test_eight.cpp
  test_filter.cpp
  test_flight.cpp
  test_fuzz_corpus.cpp
  test_generators.cpp
  test_golden_hashes.cpp
  test_grid.cpp
  test_hostile_inputs.cpp
  test_keep_right.cpp
  test_frame_layout.cpp
  test_label_layout.cpp
  test_crowd_self_weight.cpp
  test_lemma1.cpp
  test_map_grid.cpp
  test_multi_filter.cpp
  test_least_violating_screen.cpp
  test_normal.cpp
  test_opinion_estimate.cpp
  test_opinion.cpp
  test_pair_geometry.cpp
  test_pair_update.cpp
  test_palette.cpp
  test_param_table.cpp
  test_recording.cpp
  test_render_cli.cpp
  test_render_frame.cpp
  test_report_text.cpp
  test_reproduce_experiments.cpp
  test_runs_at_once.cpp
  test_scenario_errors.cpp
  test_separation_property.cpp
  test_shards.cpp
  test_step_without_pairs.cpp
  test_sweep.cpp
  test_symmetric.cpp
  test_threads.cpp
  test_two_aircraft_equality.cpp
)
include(GoogleTest)
# What every test executable links and knows.
function(sidestep_test_setup target)
  target_link_libraries(${target} PRIVATE sidestep_core sidestep_chart sidestep_render
                        sidestep_offscreen sidestep_warnings GTest::gtest_main GTest::gmock
                        nlohmann_json::nlohmann_json)
  target_compile_definitions(${target} PRIVATE
    SIDESTEP_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios"
    SIDESTEP_DOCS="${PROJECT_SOURCE_DIR}/docs"
    SIDESTEP_GOLDEN="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    SIDESTEP_BIN="${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
endfunction()

sidestep_test_setup(sidestep_tests)
target_link_libraries(sidestep_tests PRIVATE sidestep_reproduce  # reproduce's experiments in-process
                      sidestep_fuzz_inputs  # the fuzz targets, to replay their corpus
                      PkgConfig::SLEEF)  # SLEEF's scalar code, against the batches' lanes
target_compile_definitions(sidestep_tests PRIVATE
  SIDESTEP_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus")
# The same bits on every CPU (docs/scaling.md): the golden hashes and the reference step
# again with glibc's FMA and AVX code paths off, as on a CPU without them (before every
# function reaching the state came from SLEEF, four golden tests failed this way). Our
# own AVX lanes ask glibc too (core/cpu_lanes.h), so this runs them on the scalar code.
add_test(NAME GoldenHashesWithoutFmaOrAvx
         COMMAND sidestep_tests --gtest_filter=CpuLanes.*:GoldenHashes.*:TwoAircraftEquality.*)
set_tests_properties(GoldenHashesWithoutFmaOrAvx PROPERTIES ENVIRONMENT
  "GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4,-AVX")
# The end-to-end tests run the executable: build it with the tests.
add_dependencies(sidestep_tests sidestep)

# The editor's tests (under Xvfb), only where the editor is built.
if(SIDESTEP_EDITOR)
  add_executable(sidestep_editor_tests test_editor.cpp test_editor_dialogs.cpp test_editor_run.cpp)
  sidestep_test_setup(sidestep_editor_tests)
  add_dependencies(sidestep_editor_tests sidestep-editor sidestep)  # they run `sidestep run` too
endif()

# The Python module's pytest files, one CTest test each, run by the interpreter the
# module was built for.
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
foreach(test_file ${python_tests})
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;SIDESTEP_BIN=${CMAKE_BINARY_DIR}/bin;SIDESTEP_SCENARIOS=${PROJECT_SOURCE_DIR}/scenarios")
endforeach()

# Sweeps on a cluster (docs/cluster.md): 4 shards through GNU parallel, and a Slurm job
# array on a one-node Slurm that the test starts and stops itself.
foreach(engine parallel slurm)
  add_test(NAME cluster.${engine}_sweep
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/${engine}_sweep_test.sh $<TARGET_FILE:sidestep>
                   ${PROJECT_SOURCE_DIR})
endforeach()
set_tests_properties(cluster.slurm_sweep PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

add_subdirectory(bench)
add_subdirectory(fuzz)
# GCC 12 under -fsanitize=address,undefined warns maybe-uninitialized inside <regex>'s
# std::function members, a false positive: off for the files that include <regex>.
if(SIDESTEP_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(test_bench_cli.cpp test_commands_repro.cpp test_report_text.cpp
                              PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
