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
option(IGMPC_BUILD_TESTS "Build the test suite" ON)
option(IGMPC_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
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
find_package(spdlog REQUIRED)
find_package(Protobuf REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(common)
add_subdirectory(services)

if(IGMPC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

add_subdirectory(agents)
add_subdirectory(simulator)
if(IGMPC_BUILD_BENCH)
  add_subdirectory(bench)
endif()
