cmake_minimum_required(VERSION 3.25)
project(Eclat VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ECLAT_BUILD_TESTS "Build the test suites" ON)
option(ECLAT_BUILD_BENCH "Build the benchmarks" ON)
option(ECLAT_BUILD_FUZZ "Build the libFuzzer targets (Clang, instrumented build folder; see fuzz/README.md)" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(EclatWarnings)
include(EclatSanitizers)
include(EclatDependencies)

add_subdirectory(engine)
add_subdirectory(apps)
add_subdirectory(editor)
add_subdirectory(tools)

if(ECLAT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ECLAT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# Always: eclat_fuzz_replay and its fuzz.* tests; the fuzzers themselves with ECLAT_BUILD_FUZZ.
add_subdirectory(fuzz)
