# The model as a library: no OpenGL, no GLFW, no ImGui.
add_library(sidestep_core STATIC
  aircraft_order.cpp
  atomic_file.cpp
  batch_math.cpp
  bifurcation.cpp
  bifurcation_json.cpp
  bounded_recording.cpp
  bridged_spells.cpp
  broad_phase.cpp
  crowd_table.cpp
  encounters.cpp
  flight.cpp
  generators.cpp
  hash.cpp
  inspect.cpp
  map_grid.cpp
  metrics.cpp
  normal_batch.cpp
  opinion.cpp
  pair_update.cpp
  param_doc.cpp
  param_io.cpp
  param_table.cpp
  recording.cpp
  run.cpp
  safety_filter.cpp
  scenario_check.cpp
  scenario_reader.cpp
  scenario_writer.cpp
  simulation.cpp
  summary_json.cpp
  sweep.cpp
  sweep_csv.cpp
  sweep_json.cpp
  sweep_merge.cpp
  sweep_spec.cpp
  symmetry.cpp
  temp_files.cpp
  thread_pool.cpp
  toml_bounds.cpp
  work_limits.cpp
)
target_include_directories(sidestep_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# toml++ is public: core/param_io.h includes it, and a user compiled without its
# TOML_HEADER_ONLY=0 would build a second, header-only copy of the parser (ODR).
target_link_libraries(sidestep_core PRIVATE sidestep_warnings PkgConfig::BOX2D PkgConfig::SLEEF Eigen3::Eigen
                      PUBLIC PkgConfig::TOMLPP Threads::Threads nlohmann_json::nlohmann_json)
# Only these files are built for AVX (and AVX2); batch_math.cpp, flight.cpp,
# normal_batch.cpp and simulation.cpp call them after checking the CPU.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_sources(sidestep_core PRIVATE batch_math_avx.cpp)
  set_source_files_properties(batch_math_avx.cpp PROPERTIES COMPILE_OPTIONS -mavx)
  # The same for the noise's rectangle test (AVX2: 64-bit integer lanes; no FMA).
  target_sources(sidestep_core PRIVATE normal_batch_avx2.cpp)
  set_source_files_properties(normal_batch_avx2.cpp PROPERTIES COMPILE_OPTIONS -mavx2)
  # Stage 3's geometry four pairs at a time, stage 5's four aircraft (AVX, no FMA).
  target_sources(sidestep_core PRIVATE pair_geometry_avx.cpp flight_avx.cpp)
  set_source_files_properties(pair_geometry_avx.cpp flight_avx.cpp PROPERTIES COMPILE_OPTIONS -mavx)
endif()
