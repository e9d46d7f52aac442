# The model as a library: no OpenGL, no GLFW, no ImGui.
add_library(sidestep_core STATIC
  atomic_file.cpp
  bifurcation.cpp
  broad_phase.cpp
  encounters.cpp
  generators.cpp
  hash.cpp
  metrics.cpp
  opinion.cpp
  pair_update.cpp
  param_map.cpp
  recording.cpp
  run.cpp
  safety_filter.cpp
  scenario_check.cpp
  scenario_reader.cpp
  scenario_writer.cpp
  simulation.cpp
  sweep.cpp
  sweep_csv.cpp
  sweep_spec.cpp
  symmetry.cpp
  thread_pool.cpp
)
target_include_directories(sidestep_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sidestep_core PRIVATE sidestep_warnings PkgConfig::TOMLPP PkgConfig::BOX2D Eigen3::Eigen
                      PUBLIC Threads::Threads)
