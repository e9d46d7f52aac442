# What the commands produce, for any front end: JSON of runs, sweeps and bifurcation
# diagrams, and a scenario rendered headless to PNG, MP4 or frames. The command line
# (app/) and the Python module (python/) call it; it knows nothing of command lines.
add_library(sidestep_outputs STATIC
  bifurcation_json.cpp
  frame_output.cpp
  render_file.cpp
  summary_json.cpp
  sweep_json.cpp
  video_encoder.cpp
)
target_include_directories(sidestep_outputs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sidestep_outputs PUBLIC sidestep_core nlohmann_json::nlohmann_json
                      PRIVATE sidestep_render sidestep_offscreen sidestep_warnings)
