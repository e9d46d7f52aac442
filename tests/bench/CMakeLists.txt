# Benchmarks (Google Benchmark), separate from the tests. Run: build/bin/sidestep_bench,
# build/bin/sidestep_bench_crowd (or tests/bench/run_crowd_bench for the CSV).
add_executable(sidestep_bench
  bench_step.cpp
  bench_sweep.cpp
)
target_link_libraries(sidestep_bench PRIVATE sidestep_core sidestep_warnings benchmark::benchmark_main)
target_compile_definitions(sidestep_bench PRIVATE SIDESTEP_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")

add_executable(sidestep_bench_crowd
  bench_crowd.cpp
)
target_link_libraries(sidestep_bench_crowd PRIVATE sidestep_core sidestep_warnings benchmark::benchmark_main)
target_compile_definitions(sidestep_bench_crowd PRIVATE SIDESTEP_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")

# The renderer's frame rate offscreen. Run: build/bin/sidestep_render_bench
add_executable(sidestep_render_bench bench_render.cpp)
target_link_libraries(sidestep_render_bench PRIVATE sidestep_offscreen sidestep_render sidestep_warnings benchmark::benchmark_main)
target_compile_definitions(sidestep_render_bench PRIVATE SIDESTEP_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
