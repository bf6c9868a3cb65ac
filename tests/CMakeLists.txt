find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file; each sees the source tree and the shared material beside the checkout, which only
# the tests that cross-check the project's copies against it read (they skip when it is absent: shared_material.h).
get_filename_component(BURSTAR_SHARED_DEFAULT "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)
set(BURSTAR_SHARED_DIR "${BURSTAR_SHARED_DEFAULT}" CACHE PATH
    "The material the project's copies come from, for the tests' cross-checks (optional)")
file(GLOB BURSTAR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(test_source ${BURSTAR_TEST_SOURCES})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE burstar GTest::gtest GTest::gtest_main)
  target_include_directories(${test_name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${test_name} PRIVATE
    BURSTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BURSTAR_SHARED_DIR="${BURSTAR_SHARED_DIR}"
    BURSTAR_VERSION="${PROJECT_VERSION}"
    BURSTAR_CLI="$<TARGET_FILE:burstar_cli>")
  add_dependencies(${test_name} burstar_cli)
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
# test_registry opens libburstar.so with dlopen, as a plugin host would.
if(TARGET test_registry)
  target_link_libraries(test_registry PRIVATE ${CMAKE_DL_LIBS})
  target_compile_definitions(test_registry PRIVATE BURSTAR_LIBRARY="$<TARGET_FILE:burstar>")
endif()
