# A scenario rendered headless to PNG, MP4 (through the ffmpeg executable) or a folder
# of frames, for any front end: the command line (app/) and the Python module
# (app/python/) call it; it knows nothing of command lines.
add_library(sidestep_export STATIC
  frame_output.cpp
  render_file.cpp
  video_encoder.cpp
)
target_include_directories(sidestep_export PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sidestep_export PUBLIC sidestep_core
                      PRIVATE sidestep_render sidestep_offscreen sidestep_warnings)
