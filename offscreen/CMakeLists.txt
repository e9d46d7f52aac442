# The headless GL context (OSMesa): used by `sidestep render` and the render tests.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(sidestep_offscreen STATIC osmesa_context.cpp)
target_include_directories(sidestep_offscreen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sidestep_offscreen PUBLIC sidestep_render PRIVATE sidestep_warnings PkgConfig::OSMESA)
