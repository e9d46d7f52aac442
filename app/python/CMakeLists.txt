# The Python module `sidestep` (pybind11), built into build/python/ so that
# `PYTHONPATH=build/python python3 -c "import sidestep"` works (docs/python.md).
pybind11_add_module(sidestep_python MODULE NO_EXTRAS
  inspect_binding.cpp
  json_to_python.cpp
  module.cpp
  overrides.cpp
  render_binding.cpp
  run_binding.cpp
  scenario_binding.cpp
  scenario_keys.cpp
  studies_binding.cpp
  trace.cpp
)
set_target_properties(sidestep_python PROPERTIES OUTPUT_NAME sidestep
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_compile_definitions(sidestep_python PRIVATE SIDESTEP_VERSION="${PROJECT_VERSION}")
target_link_libraries(sidestep_python PRIVATE sidestep_core sidestep_export sidestep_warnings
                      PkgConfig::TOMLPP)

