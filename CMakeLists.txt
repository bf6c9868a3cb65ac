cmake_minimum_required(VERSION 3.16)
project(burstar VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(BURSTAR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BURSTAR_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(BURSTAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize.sh)" OFF)
option(BURSTAR_FUZZ "Build the libFuzzer targets of fuzz/; clang only, implies BURSTAR_SANITIZE (scripts/fuzz.sh)" OFF)

# Set before any target, so that every target of the tree (library, tool, tests, fuzz targets) is instrumented.
if(BURSTAR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BURSTAR_FUZZ needs clang for libFuzzer, e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(BURSTAR_SANITIZE ON)
  # Coverage feedback for the fuzzer from the library too, not only from the fuzz targets' own code.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(BURSTAR_SANITIZE)
  # No recovery: the first finding fails the test or the fuzz run instead of scrolling past.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)

# OMPL 1.5.2 exports variables only (no imported target before 1.7), and its pkg-config file is broken on
# Debian 12; wrap the variables in an interface target of our own.
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options filesystem system serialization)
find_package(Threads REQUIRED)
find_path(TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)
set(BURSTAR_OMPL_TARGET_GLOBAL ON)
include(${PROJECT_SOURCE_DIR}/cmake/burstar_ompl_target.cmake)

file(GLOB_RECURSE BURSTAR_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/*.cpp ${PROJECT_SOURCE_DIR}/ompl_plugins/*.cpp)
list(FILTER BURSTAR_SOURCES EXCLUDE REGEX "/src/cli/")

# Shared, so that its private dependencies stay private for applications (and dlopen works on it).
add_library(burstar SHARED ${BURSTAR_SOURCES})
add_library(burstar::burstar ALIAS burstar)
# 0.x makes no ABI promise across minor versions, so the soname carries the minor version too.
set_target_properties(burstar PROPERTIES VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(burstar PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(burstar PRIVATE ${TINYXML_INCLUDE_DIR} ${urdfdom_INCLUDE_DIRS})
target_link_libraries(burstar
  PUBLIC burstar::ompl fcl Eigen3::Eigen Boost::filesystem Boost::system Threads::Threads
  PRIVATE ${urdfdom_LIBRARIES} ${TINYXML_LIBRARY} yaml-cpp assimp::assimp Boost::program_options ${CMAKE_DL_LIBS})
target_compile_options(burstar PRIVATE -Wall -Wextra)
# A call inside the library goes to the library's own function, directly: not through the PLT, and open to
# inlining within its file. Without this, every call between the checker's parts (kinematics, sphere placement,
# the world's pairs) was an indirect jump, and none was inlined. No user replaces burstar's functions by symbol.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-fno-semantic-interposition BURSTAR_HAS_NO_SEMANTIC_INTERPOSITION)
if(BURSTAR_HAS_NO_SEMANTIC_INTERPOSITION)
  target_compile_options(burstar PRIVATE -fno-semantic-interposition)
endif()
target_link_options(burstar PRIVATE -Wl,-Bsymbolic-functions)
target_compile_definitions(burstar PRIVATE TIXML_USE_STL)

file(GLOB BURSTAR_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
# The commit the tool is built from, looked up at every build (the file changes only with the commit).
set(BURSTAR_COMMIT_SOURCE ${PROJECT_BINARY_DIR}/generated/burstar_commit.cpp)
add_custom_target(burstar_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${BURSTAR_COMMIT_SOURCE}
          -P ${PROJECT_SOURCE_DIR}/cmake/burstar_commit.cmake
  BYPRODUCTS ${BURSTAR_COMMIT_SOURCE}
  COMMENT "Looking up the commit burstar is built from")
add_executable(burstar_cli ${BURSTAR_CLI_SOURCES} ${BURSTAR_COMMIT_SOURCE})
add_dependencies(burstar_cli burstar_commit)
set_target_properties(burstar_cli PROPERTIES OUTPUT_NAME burstar RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(burstar_cli PRIVATE burstar burstar_bench Boost::program_options)
target_compile_options(burstar_cli PRIVATE -Wall -Wextra)
target_compile_definitions(burstar_cli PRIVATE
  BURSTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BURSTAR_VERSION="${PROJECT_VERSION}"
  BURSTAR_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}")
# The installed tool finds the installed library next to it.
set_target_properties(burstar_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

include(cmake/burstar_install.cmake)

if(BURSTAR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# bench/ holds the `burstar bench` runner the CLI links (always) and the micro-benchmarks (BURSTAR_BUILD_BENCH).
add_subdirectory(bench)
if(BURSTAR_FUZZ)
  add_subdirectory(fuzz)
endif()
