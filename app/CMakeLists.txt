# The executables. Nothing here is reusable; nothing depends on app/.
add_executable(sidestep
  bifurcation_plot.cpp
  cmd_bench.cpp
  cmd_bifurcation.cpp
  cmd_map.cpp
  cmd_render.cpp
  cmd_reproduce.cpp
  cmd_run.cpp
  cmd_sweep.cpp
  frame_output.cpp
  main.cpp
  map_run.cpp
  options.cpp
  output_files.cpp
  progress_bar.cpp
  scenario_options.cpp
  summary_output.cpp
  sweep_output.cpp
  trace_csv.cpp
  trace_charts.cpp
  video_encoder.cpp
)
target_compile_definitions(sidestep PRIVATE SIDESTEP_VERSION="${PROJECT_VERSION}"
  SIDESTEP_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
target_link_libraries(sidestep PRIVATE sidestep_core sidestep_chart sidestep_render sidestep_offscreen
                      sidestep_warnings nlohmann_json::nlohmann_json)
add_subdirectory(editor)
