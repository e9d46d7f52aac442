# The headless GL context (OSMesa), a target of its own: the renderer never creates a
# context; `sidestep render`, the render tests and the benchmark choose this one.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(sidestep_offscreen STATIC osmesa_context.cpp)
target_include_directories(sidestep_offscreen PUBLIC ${PROJECT_SOURCE_DIR})
# Only OSMesa's headers: the library is loaded with dlopen when a context is made.
target_include_directories(sidestep_offscreen PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(sidestep_offscreen PUBLIC sidestep_render PRIVATE sidestep_warnings ${CMAKE_DL_LIBS})
