cmake_minimum_required(VERSION 3.22)
project(sidestep VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Sanitizer builds (docs/reliability.md): SIDESTEP_SANITIZE=address gives ASan + UBSan,
# =thread gives TSan; every target, our code and the Debian sources we compile in.
set(SIDESTEP_SANITIZE "" CACHE STRING "address (ASan + UBSan), thread (TSan) or empty")
if(SIDESTEP_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
elseif(SIDESTEP_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT SIDESTEP_SANITIZE STREQUAL "")
  message(FATAL_ERROR "SIDESTEP_SANITIZE must be address, thread or empty")
endif()

# libFuzzer targets (tests/fuzz, scripts/fuzz): clang only; builds core and the targets.
option(SIDESTEP_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(SIDESTEP_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Warnings are errors in our own code (not in the Debian sources we compile in).
add_library(sidestep_warnings INTERFACE)
target_compile_options(sidestep_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)

find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(BOX2D REQUIRED IMPORTED_TARGET box2d)
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# The Python module is built for, and tested with, Debian's interpreter: it sees
# python3-numpy and python3-pytest, where a python3 that comes first on PATH (a
# pyenv shim, say) may not. -DPython3_EXECUTABLE=... picks another one.
if(EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)
# The static libraries also go into the Python module (a shared object). GCC would
# then assume their functions can be interposed and stop inlining them;
# -fno-semantic-interposition keeps the code of the executables as it was.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options($<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)

# The one font of charts, videos and the editor (fonts-dejavu-core).
set(SIDESTEP_FONT_FILE /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
    CACHE FILEPATH "The TrueType font sidestep draws text with")

# The interactive editor needs GLFW, Dear ImGui and its example backends; without them
# the rest (and the core tests) still builds.
option(SIDESTEP_EDITOR "Build sidestep-editor (GLFW + Dear ImGui)" ON)
set(IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends
    CACHE PATH "Folder holding imgui_impl_glfw.cpp and imgui_impl_opengl3.cpp")
set(IMGUI_BACKENDS_INCLUDE_DIR /usr/include/imgui/backends
    CACHE PATH "Folder holding imgui_impl_glfw.h and imgui_impl_opengl3.h")
if(SIDESTEP_EDITOR)
  pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
  pkg_check_modules(GLFW IMPORTED_TARGET glfw3)
  find_package(OpenGL)
  if(NOT IMGUI_FOUND OR NOT GLFW_FOUND OR NOT OpenGL_FOUND
     OR NOT EXISTS ${IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp
     OR NOT EXISTS ${IMGUI_BACKENDS_INCLUDE_DIR}/imgui_impl_glfw.h)
    message(WARNING "sidestep-editor and its tests are not built: GLFW, Dear ImGui, OpenGL or "
                    "the ImGui backends (IMGUI_BACKENDS_DIR, IMGUI_BACKENDS_INCLUDE_DIR) are "
                    "missing; scripts/setup installs them, -DSIDESTEP_EDITOR=OFF silences this")
    set(SIDESTEP_EDITOR OFF)
  endif()
endif()

add_subdirectory(core)
if(SIDESTEP_FUZZ)
  add_subdirectory(tests/fuzz)  # nothing else: no GL, no tests
  return()
endif()
add_subdirectory(render)
add_subdirectory(app)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests)
endif()
