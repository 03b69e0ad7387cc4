# SPDX-License-Identifier: Apache-2.0
# Which parts of igmpc this configure builds, from the IGMPC_BUILD_* options and the
# dependencies found. The core (igmpc::core, igmpc::report) needs Eigen alone and is always
# built. Every other part is on by default and turned off, with one message naming what is
# missing, when a dependency is not found; with IGMPC_REQUIRE_ALL_PARTS that is an error instead.
# A part turned off here is a normal variable over the cache option, so the next configure
# looks for the dependency again.
#
#   part                     needs                                         builds
#   (always)                 Eigen                                         igmpc::core, igmpc::report
#   IGMPC_BUILD_SCENARIO     Protobuf (+ CLI11, spdlog for the command)    igmpc::scenario, igmpc
#   IGMPC_BUILD_REFINER      Ipopt (pkg-config), spdlog                    igmpc::refine
#   IGMPC_BUILD_RUNTIME      Fast DDS 2.9, fastcdr, fastddsgen,            igmpc::runtime,
#                            nlohmann_json, CLI11, spdlog, the scenario    igmpc::dds, igmpc::nodes,
#                                                                          igmpc-simulator, -agent,
#                                                                          -coordinator
#   IGMPC_BUILD_VIEWER       the runtime part, Boost.Beast (headers)       igmpc-viewer
#   IGMPC_BUILD_TESTS        every part above, GoogleTest                  tests/
#   IGMPC_BUILD_BENCH        the scenario part, Google Benchmark           bench/

# igmpc_part_off(OPTION REASON...): turns OPTION off for this configure because of REASON (the
# arguments after OPTION, joined).
function(igmpc_part_off option)
  string(JOIN "" reason ${ARGN})
  if(IGMPC_REQUIRE_ALL_PARTS)
    message(FATAL_ERROR "igmpc: ${option} cannot be built: ${reason} (IGMPC_REQUIRE_ALL_PARTS "
                        "is on; install the Debian packages deploy/bootstrap.sh lists)")
  endif()
  message(WARNING "igmpc: ${option} is OFF: ${reason}. Install it (deploy/bootstrap.sh lists the "
                  "Debian packages) or pass -D${option}=OFF to silence this message.")
  set(${option} OFF PARENT_SCOPE)
endfunction()

# igmpc_missing(OUT dependency...): the dependencies of the list not found (a name whose
# <name>_FOUND is false), as one comma separated text in OUT (empty if all were found).
function(igmpc_missing out)
  set(missing "")
  foreach(dependency IN LISTS ARGN)
    if(NOT ${dependency}_FOUND)
      list(APPEND missing ${dependency})
    endif()
  endforeach()
  list(JOIN missing ", " missing)
  set(${out} "${missing}" PARENT_SCOPE)
endfunction()

# Looked for once, quietly: several parts share them. CMAKE_DISABLE_FIND_PACKAGE_<name> hides
# one (tests/install checks a configure without them).
find_package(spdlog QUIET)
find_package(CLI11 QUIET)
find_package(nlohmann_json 3 QUIET)

if(IGMPC_BUILD_SCENARIO)
  find_package(Protobuf QUIET)
  igmpc_missing(missing Protobuf)
  if(missing)
    igmpc_part_off(IGMPC_BUILD_SCENARIO "not found: ${missing} (Debian: libprotobuf-dev "
                   "protobuf-compiler)")
  endif()
endif()
# The igmpc command: the scenario part's front end.
set(IGMPC_BUILD_COMMAND ${IGMPC_BUILD_SCENARIO})
if(IGMPC_BUILD_COMMAND)
  igmpc_missing(missing CLI11 spdlog)
  if(missing)
    set(IGMPC_BUILD_COMMAND OFF)
    message(WARNING "igmpc: the igmpc command is not built: not found: ${missing} (Debian: "
                    "libcli11-dev libspdlog-dev)")
  endif()
endif()

if(IGMPC_BUILD_REFINER)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
  endif()
  set(Ipopt_FOUND ${IPOPT_FOUND})
  igmpc_missing(missing Ipopt spdlog)
  if(missing)
    igmpc_part_off(IGMPC_BUILD_REFINER "not found: ${missing} (Debian: coinor-libipopt-dev "
                   "pkg-config libspdlog-dev)")
  endif()
endif()

if(IGMPC_BUILD_RUNTIME)
  find_package(fastcdr QUIET)
  find_package(fastrtps 2.9 QUIET)
  find_program(FASTDDSGEN fastddsgen)
  set(fastddsgen_FOUND TRUE)
  if(NOT FASTDDSGEN)
    set(fastddsgen_FOUND FALSE)
  endif()
  set(scenario_part_FOUND ${IGMPC_BUILD_SCENARIO})
  igmpc_missing(missing fastrtps fastcdr fastddsgen nlohmann_json CLI11 spdlog scenario_part)
  if(missing)
    string(REPLACE "scenario_part" "the scenario part (IGMPC_BUILD_SCENARIO)" missing
           "${missing}")
    igmpc_part_off(IGMPC_BUILD_RUNTIME "not found: ${missing} (Debian: libfastrtps-dev "
                   "libfastcdr-dev fastddsgen nlohmann-json3-dev libcli11-dev libspdlog-dev)")
  endif()
endif()

if(IGMPC_BUILD_VIEWER)
  # Header-only: Boost.Beast and Boost.Asio (Debian: libboost-dev).
  find_package(Boost 1.74 QUIET)
  set(runtime_part_FOUND ${IGMPC_BUILD_RUNTIME})
  igmpc_missing(missing Boost runtime_part)
  if(missing)
    string(REPLACE "runtime_part" "the runtime part (IGMPC_BUILD_RUNTIME)" missing "${missing}")
    igmpc_part_off(IGMPC_BUILD_VIEWER "not found: ${missing} (Debian: libboost-dev)")
  endif()
endif()

if(IGMPC_BUILD_TESTS)
  find_package(GTest QUIET)
  set(missing "")
  foreach(part SCENARIO REFINER RUNTIME VIEWER)
    if(NOT IGMPC_BUILD_${part})
      list(APPEND missing IGMPC_BUILD_${part})
    endif()
  endforeach()
  if(NOT IGMPC_BUILD_COMMAND)
    list(APPEND missing "the igmpc command")
  endif()
  if(NOT GTest_FOUND)
    list(APPEND missing "GoogleTest (Debian: libgtest-dev libgmock-dev)")
  endif()
  if(missing)
    list(JOIN missing ", " missing)
    igmpc_part_off(IGMPC_BUILD_TESTS "the test suite needs every part, and these are off or "
                   "missing: ${missing}")
  endif()
endif()

if(IGMPC_BUILD_BENCH)
  find_package(benchmark QUIET)
  set(scenario_part_FOUND ${IGMPC_BUILD_COMMAND})
  igmpc_missing(missing benchmark scenario_part)
  if(missing)
    string(REPLACE "scenario_part" "the igmpc command (IGMPC_BUILD_SCENARIO)" missing
           "${missing}")
    igmpc_part_off(IGMPC_BUILD_BENCH "not found: ${missing} (Debian: libbenchmark-dev)")
  endif()
endif()

# spdlog: the logging layer of the refiner, the runtime and the command.
if(spdlog_FOUND AND (IGMPC_BUILD_REFINER OR IGMPC_BUILD_RUNTIME OR IGMPC_BUILD_COMMAND))
  set(IGMPC_BUILD_LOGGING ON)
else()
  set(IGMPC_BUILD_LOGGING OFF)
endif()

set(parts "core, report")
foreach(part LOGGING SCENARIO REFINER RUNTIME COMMAND VIEWER TESTS BENCH)
  if(IGMPC_BUILD_${part})
    string(TOLOWER ${part} name)
    string(APPEND parts ", ${name}")
  endif()
endforeach()
message(STATUS "igmpc ${PROJECT_VERSION}: building ${parts}")
