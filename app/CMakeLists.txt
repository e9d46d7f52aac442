# The executables. Nothing here is reusable; nothing depends on app/ but the tests
# of sidestep_reproduce.

# What both executables share: the command-line reader.
add_library(sidestep_app STATIC options.cpp seed_list.cpp)
target_include_directories(sidestep_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sidestep_app PUBLIC sidestep_core PRIVATE sidestep_warnings)  # core/work_limits.h

# `sidestep reproduce`: its experiments, the report's text and figures, and the
# charts it shares with `map` and `bifurcation`. A library so that the tests can
# run the experiments in-process and feed the writer results built by hand.
add_library(sidestep_reproduce STATIC
  bifurcation_plot.cpp
  map_run.cpp
  reproduce/claims.cpp
  reproduce/experiment_bifurcation.cpp
  reproduce/experiment_common.cpp
  reproduce/experiment_encounters.cpp
  reproduce/experiment_maps.cpp
  reproduce/experiment_settings.cpp
  reproduce/experiment_sweeps.cpp
  reproduce/experiment_symmetric.cpp
  reproduce/opinion_transient.cpp
  reproduce/report_analysis.cpp
  reproduce/report_encounters.cpp
  reproduce/report_figures.cpp
  reproduce/report_format.cpp
  reproduce/report_text.cpp
  trace_charts.cpp
)
target_include_directories(sidestep_reproduce PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sidestep_reproduce PUBLIC sidestep_core sidestep_chart nlohmann_json::nlohmann_json
                      PRIVATE sidestep_warnings)

add_executable(sidestep
  cmd_bench.cpp
  cmd_bifurcation.cpp
  cmd_crowds.cpp
  cmd_inspect.cpp
  cmd_keys.cpp
  cmd_map.cpp
  cmd_render.cpp
  cmd_reproduce.cpp
  cmd_run.cpp
  cmd_sweep.cpp
  main.cpp
  output_files.cpp
  output_note.cpp
  progress_bar.cpp
  scenario_options.cpp
  summary_output.cpp
  sweep_output.cpp
  trace_csv.cpp
)
target_compile_definitions(sidestep PRIVATE SIDESTEP_VERSION="${PROJECT_VERSION}"
  SIDESTEP_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
target_link_libraries(sidestep PRIVATE sidestep_app sidestep_reproduce sidestep_core sidestep_chart
                      sidestep_export sidestep_warnings nlohmann_json::nlohmann_json)
if(SIDESTEP_EDITOR)
  add_subdirectory(editor)
endif()
add_subdirectory(python)
