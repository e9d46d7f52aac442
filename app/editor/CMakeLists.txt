# sidestep-editor: the interactive scenario editor (Dear ImGui 1.86 + GLFW + OpenGL 3.3).
# The top-level CMakeLists.txt found ImGui, GLFW, OpenGL and the backends' folders.

# Debian ships ImGui's GLFW and OpenGL3 backends as example sources: they are not our
# code, so they get their own target without our -Werror flags.
add_library(imgui_backends STATIC
  ${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
  ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp
)
target_include_directories(imgui_backends SYSTEM PUBLIC ${IMGUI_BACKENDS_INCLUDE_DIR})
# imgui 1.86's GL loader fills a union of 54 pointers through its 53-entry array view
# (ptr[53] in load_procs): in bounds of the union, out of bounds of the array for
# UBSan. Only that check, only that file; ASan still watches its memory.
if(SIDESTEP_SANITIZE STREQUAL "address")
  set_source_files_properties(${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp
                              PROPERTIES COMPILE_OPTIONS -fno-sanitize=bounds)
endif()
target_link_libraries(imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::GLFW OpenGL::GL ${CMAKE_DL_LIBS})

add_executable(sidestep-editor
  app_loop.cpp
  camera.cpp
  dialogs.cpp
  document.cpp
  editing.cpp
  file_browser.cpp
  file_dialog.cpp
  help_window.cpp
  live_run.cpp
  main.cpp
  live_recording.cpp
  live_values.cpp
  map_draw.cpp
  map_input.cpp
  panel_aircraft.cpp
  panel_params.cpp
  panel_plots.cpp
  panel_run.cpp
  param_widget.cpp
  perturbation.cpp
  recent_files.cpp
  screenshot.cpp
  script.cpp
  script_parse.cpp
  shortcuts.cpp
  ui_marks.cpp
  video_export.cpp
  widgets.cpp
  window.cpp
)
target_compile_definitions(sidestep-editor PRIVATE SIDESTEP_VERSION="${PROJECT_VERSION}")
target_link_libraries(sidestep-editor PRIVATE sidestep_app sidestep_core sidestep_render sidestep_warnings
                      imgui_backends)
