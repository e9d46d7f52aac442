# The OpenGL 3.3-core renderer. Draws into whatever context is current; links no GL
# library: the entry point passes its get-proc-address (see gl_api.h).
add_library(sidestep_render STATIC
  camera.cpp
  draw_list.cpp
  figure_painter.cpp
  font_atlas.cpp
  frame_target.cpp
  gl_api.cpp
  image_io.cpp
  legend.cpp
  opinion_plot.cpp
  palette.cpp
  renderer.cpp
  scene_painter.cpp
)
target_include_directories(sidestep_render PUBLIC ${PROJECT_SOURCE_DIR}
                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(sidestep_render PRIVATE SIDESTEP_FONT="${SIDESTEP_FONT_FILE}")

# The GLSL shaders live in assets/shaders/ and are embedded as strings (render/shaders.h,
# generated); editing one re-runs this step.
set(SIDESTEP_SHADER_DIR ${PROJECT_SOURCE_DIR}/assets/shaders)
file(READ ${SIDESTEP_SHADER_DIR}/scene.vert SIDESTEP_VERTEX_SHADER)
file(READ ${SIDESTEP_SHADER_DIR}/scene.frag SIDESTEP_FRAGMENT_SHADER)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${SIDESTEP_SHADER_DIR}/scene.vert ${SIDESTEP_SHADER_DIR}/scene.frag)
configure_file(shaders.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/render/shaders.h @ONLY)
target_link_libraries(sidestep_render PUBLIC sidestep_core PRIVATE sidestep_warnings sidestep_stb)

# The stb implementations (Debian's libstb-dev headers), without our warning flags.
add_library(sidestep_stb STATIC stb_impl.c)
target_compile_options(sidestep_stb PRIVATE -w)
target_link_libraries(sidestep_stb PRIVATE m)

# sidestep_chart: CPU charts (line charts, heat maps) to PNG; no GL.
add_library(sidestep_chart STATIC
  canvas.cpp
  chart.cpp
  chart_parts.cpp
  heat_map.cpp
)
target_include_directories(sidestep_chart PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(sidestep_chart PRIVATE
  SIDESTEP_FONT="${SIDESTEP_FONT_FILE}")
target_link_libraries(sidestep_chart PRIVATE sidestep_core sidestep_warnings)
add_subdirectory(offscreen)
add_subdirectory(export)
