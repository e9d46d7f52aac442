# The executables. Nothing here is reusable; nothing depends on app/.
add_executable(sidestep
  cmd_render.cpp
  cmd_run.cpp
  frame_output.cpp
  main.cpp
  options.cpp
  progress_bar.cpp
  scenario_options.cpp
  summary_output.cpp
  trace_csv.cpp
  video_encoder.cpp
)
target_compile_definitions(sidestep PRIVATE SIDESTEP_VERSION="${PROJECT_VERSION}")
target_link_libraries(sidestep PRIVATE sidestep_core sidestep_render sidestep_offscreen sidestep_warnings nlohmann_json::nlohmann_json)
add_subdirectory(editor)
