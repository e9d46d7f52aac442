# sidestep_chart: CPU charts (line charts, heat maps) to PNG; no GL.
add_library(sidestep_chart STATIC
  canvas.cpp
  chart.cpp
)
target_include_directories(sidestep_chart PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(sidestep_chart PRIVATE
  SIDESTEP_FONT="${PROJECT_SOURCE_DIR}/assets/fonts/DejaVuSans.ttf")
target_link_libraries(sidestep_chart PRIVATE sidestep_core sidestep_warnings)
