# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(igmpc VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Planning under uncertainty with Model Predictive Control for information gathering")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(IGMPC_WERROR "Treat warnings in igmpc's own code as errors" ON)
# The parts of igmpc and what each needs besides Eigen (the core needs Eigen alone). A part whose
# dependency is missing is turned off with one configure message (igmpc_part_off) unless
# IGMPC_REQUIRE_ALL_PARTS is on, as in deploy/test.sh, which tests everything.
option(IGMPC_BUILD_SCENARIO
       "igmpc::scenario (Protobuf): scenario files and run records; the igmpc command" ON)
option(IGMPC_BUILD_REFINER "igmpc::refine (Ipopt): continuous refinement of plans" ON)
option(IGMPC_BUILD_RUNTIME
       "igmpc::dds and igmpc::runtime (Fast DDS, fastddsgen): the fleet's processes" ON)
option(IGMPC_BUILD_VIEWER
       "igmpc-viewer (Boost.Beast, header-only): the live web and Foxglove view of a fleet" ON)
option(IGMPC_BUILD_TESTS "Build the test suite (needs every part and GoogleTest)" ON)
option(IGMPC_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(IGMPC_REQUIRE_ALL_PARTS "Fail the configure if a part would be off for a missing dependency"
       OFF)
# deploy/test.sh turns it off in build/: the unit tests run in its sanitized build instead.
option(IGMPC_UNIT_TESTS "Build the unit test executables (tests/unit, ctest label unit)" ON)
option(IGMPC_SANITIZE "Build every target with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(IGMPC_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)

# Directory-wide, so the generated Protobuf and Fast DDS code is checked too. Any undefined
# behaviour aborts the process (no recover), so a test that hits one fails.
if(IGMPC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(IGMPC_FUZZ AND NOT IGMPC_BUILD_TESTS)
  message(FATAL_ERROR "IGMPC_FUZZ=ON needs IGMPC_BUILD_TESTS=ON (the fuzz targets are in tests/fuzz)")
endif()

# Warnings for the project's own targets only (generated code gets its own flags).
add_library(igmpc_warnings INTERFACE)
target_compile_options(igmpc_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${IGMPC_WERROR}>:-Werror>)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
include(cmake/igmpc_parts.cmake)

add_subdirectory(common)
include(cmake/igmpc_version.cmake)
add_subdirectory(services)

if(IGMPC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(IGMPC_BUILD_RUNTIME)
  add_subdirectory(agents)
  add_subdirectory(simulator)
endif()
if(IGMPC_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(cmake/igmpc_install.cmake)
include(cmake/igmpc_package.cmake)
if(IGMPC_BUILD_TESTS)
  add_subdirectory(tests/install)
endif()
