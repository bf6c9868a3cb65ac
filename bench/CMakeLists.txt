# burstar bench: the .cfg reader and the runner behind the `burstar bench` command (linked into burstar_cli).
# Always built, since the CLI needs it; BURSTAR_BUILD_BENCH only switches the micro-benchmarks below.
add_library(burstar_bench STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/benchmark_config.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/benchmark_runner.cpp)
target_include_directories(burstar_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(burstar_bench PUBLIC burstar Boost::filesystem Boost::system)
target_compile_options(burstar_bench PRIVATE -Wall -Wextra)

if(BURSTAR_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB BURSTAR_MICRO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/micro/*.cpp)
  if(BURSTAR_MICRO_SOURCES)
    add_executable(burstar_micro ${BURSTAR_MICRO_SOURCES})
    target_link_libraries(burstar_micro PRIVATE burstar benchmark::benchmark)
    target_compile_options(burstar_micro PRIVATE -Wall -Wextra)
    target_compile_definitions(burstar_micro PRIVATE BURSTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
  # How far past their time limit the planners return (docs/results.md, "Time-limit overshoot").
  add_executable(burstar_overshoot ${CMAKE_CURRENT_SOURCE_DIR}/overshoot.cpp)
  target_link_libraries(burstar_overshoot PRIVATE burstar)
  target_compile_options(burstar_overshoot PRIVATE -Wall -Wextra)
  target_compile_definitions(burstar_overshoot PRIVATE BURSTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Eager against lazy edge checks (docs/results.md, "Lazy edges").
  add_executable(burstar_lazy_edges ${CMAKE_CURRENT_SOURCE_DIR}/lazy_edges.cpp)
  target_link_libraries(burstar_lazy_edges PRIVATE burstar)
  target_compile_options(burstar_lazy_edges PRIVATE -Wall -Wextra)
  target_compile_definitions(burstar_lazy_edges PRIVATE BURSTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Scenes of many objects: box_panda 0001 with far boxes (docs/results.md, issue 15 item 5).
  add_executable(burstar_far_boxes ${CMAKE_CURRENT_SOURCE_DIR}/far_boxes.cpp)
  target_link_libraries(burstar_far_boxes PRIVATE burstar)
  target_compile_options(burstar_far_boxes PRIVATE -Wall -Wextra)
  target_compile_definitions(burstar_far_boxes PRIVATE BURSTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Issue 13's table: repeated solve() calls and cost thresholds (docs/results.md, "The anytime contract").
  add_executable(burstar_anytime_contract ${CMAKE_CURRENT_SOURCE_DIR}/anytime_contract.cpp)
  target_link_libraries(burstar_anytime_contract PRIVATE burstar)
  target_compile_options(burstar_anytime_contract PRIVATE -Wall -Wextra)
endif()
