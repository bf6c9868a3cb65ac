# libFuzzer targets, one per input parser (BURSTAR_FUZZ=ON; scripts/fuzz.sh builds and runs them). The library
# beneath is built with the same sanitizers and coverage instrumentation by the top-level CMakeLists.txt.
foreach(parser robot scene request bench_config)
  add_executable(fuzz_${parser} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${parser}.cpp)
  target_link_libraries(fuzz_${parser} PRIVATE burstar)
  target_include_directories(fuzz_${parser} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(fuzz_${parser} PRIVATE -fsanitize=fuzzer -Wall -Wextra)
  target_link_options(fuzz_${parser} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${parser} PRIVATE BURSTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
target_link_libraries(fuzz_bench_config PRIVATE burstar_bench)
add_custom_target(fuzz_targets DEPENDS fuzz_robot fuzz_scene fuzz_request fuzz_bench_config)
