# The executables. Nothing here is reusable; nothing depends on app/.
add_executable(sidestep
  cmd_run.cpp
  main.cpp
  options.cpp
  summary_output.cpp
  trace_csv.cpp
)
target_compile_definitions(sidestep PRIVATE SIDESTEP_VERSION="${PROJECT_VERSION}")
target_link_libraries(sidestep PRIVATE sidestep_core sidestep_warnings nlohmann_json::nlohmann_json)
add_subdirectory(editor)
