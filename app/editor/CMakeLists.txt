# sidestep-editor: the interactive scenario editor (Dear ImGui 1.86 + GLFW + OpenGL 3.3).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
find_package(OpenGL REQUIRED)

# Debian ships ImGui's GLFW and OpenGL3 backends as example sources: they are not our
# code, so they get their own target without our -Werror flags.
set(IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends
    CACHE PATH "Folder holding imgui_impl_glfw.cpp and imgui_impl_opengl3.cpp")
add_library(imgui_backends STATIC
  ${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
  ${IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp
)
target_include_directories(imgui_backends SYSTEM PUBLIC /usr/include/imgui/backends)
target_link_libraries(imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::GLFW OpenGL::GL ${CMAKE_DL_LIBS})

add_executable(sidestep-editor
  ../options.cpp
  app_loop.cpp
  camera.cpp
  dialogs.cpp
  document.cpp
  editing.cpp
  live_run.cpp
  main.cpp
  live_recording.cpp
  map_draw.cpp
  map_input.cpp
  panel_aircraft.cpp
  panel_params.cpp
  panel_plots.cpp
  panel_run.cpp
  param_widget.cpp
  screenshot.cpp
  script.cpp
  shortcuts.cpp
  video_export.cpp
  widgets.cpp
)
target_include_directories(sidestep-editor PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(sidestep-editor PRIVATE SIDESTEP_VERSION="${PROJECT_VERSION}")
target_link_libraries(sidestep-editor PRIVATE sidestep_core sidestep_render sidestep_warnings imgui_backends)
