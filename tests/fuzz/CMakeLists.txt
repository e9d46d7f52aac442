# libFuzzer targets (clang): scripts/fuzz builds them into build-fuzz and runs them;
# docs/reliability.md says how to run them longer.
add_library(sidestep_fuzz_inputs STATIC fuzz_inputs.cpp)
target_link_libraries(sidestep_fuzz_inputs PUBLIC sidestep_core PRIVATE sidestep_warnings)
target_include_directories(sidestep_fuzz_inputs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
if(SIDESTEP_FUZZ)
  foreach(target scenario_text set_lines shard_csv)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE sidestep_fuzz_inputs sidestep_warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
