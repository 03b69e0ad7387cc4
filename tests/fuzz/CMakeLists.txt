# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets (issue 7, "Bad input"): bytes from outside a process through the code that
# parses them. One target per concept:
#   scenario_loader_fuzzer  scenario text through the loader and validation `igmpc run` uses.
#   dds_sample_fuzzer       a received payload of any topic through the generated
#                           deserialisation, fromMsg and the SampleValidator.
# Built only with IGMPC_FUZZ=ON; deploy/sanitize.sh builds them with IGMPC_SANITIZE=ON and runs
# each for a bounded time from the seed corpora made here (build tree: tests/fuzz/seeds/<target>,
# tests/fuzz/scenario.dict). ctest runs every seed once (label fuzz).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR
    "IGMPC_FUZZ=ON needs clang's libFuzzer, but the C++ compiler is ${CMAKE_CXX_COMPILER_ID} "
    "(${CMAKE_CXX_COMPILER}). Configure a fresh build directory with -DCMAKE_CXX_COMPILER=clang++ "
    "(Debian packages clang and libclang-rt-14-dev), or leave IGMPC_FUZZ off.")
endif()
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
]] IGMPC_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
if(NOT IGMPC_HAVE_LIBFUZZER)
  message(FATAL_ERROR
    "IGMPC_FUZZ=ON: ${CMAKE_CXX_COMPILER} cannot link with -fsanitize=fuzzer: install the libFuzzer "
    "runtime (Debian package libclang-rt-14-dev; deploy/bootstrap.sh lists it).")
endif()

# Coverage feedback from the code under test, not just from the fuzz targets. Everything that
# links these libraries then needs the coverage callbacks, hence the interface link option (a
# no-op next to -fsanitize=address, which provides them).
foreach(library igmpc_core igmpc_scenario igmpc_report igmpc_dds igmpc_dds_types)
  target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()
target_link_options(igmpc_core INTERFACE -fsanitize=fuzzer-no-link)

set(IGMPC_FUZZ_SEEDS_DIR ${CMAKE_CURRENT_BINARY_DIR}/seeds)

# --- scenario_loader_fuzzer: seeded with every scenario file of the repository -------------------
# (scenarios/, the bad corpus, and seed_scenarios/: options no shipped scenario turns on)
add_executable(scenario_loader_fuzzer scenario_loader_fuzzer.cc)
target_compile_options(scenario_loader_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(scenario_loader_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_libraries(scenario_loader_fuzzer PRIVATE igmpc::scenario igmpc_warnings)

file(GLOB scenario_seed_files CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/scenarios/*.textproto
  ${PROJECT_SOURCE_DIR}/tests/fuzz/seed_scenarios/*.textproto
  ${PROJECT_SOURCE_DIR}/tests/unit/scenario/bad/*.textproto)
set(scenario_seeds_dir ${IGMPC_FUZZ_SEEDS_DIR}/scenario_loader)
set(scenario_seed_commands "")
foreach(file IN LISTS scenario_seed_files)
  # Prefixed with their folder: scenarios/ and bad/ may hold files of the same name.
  get_filename_component(folder ${file} DIRECTORY)
  get_filename_component(folder ${folder} NAME)
  get_filename_component(name ${file} NAME)
  list(APPEND scenario_seed_commands
       COMMAND ${CMAKE_COMMAND} -E copy ${file} ${scenario_seeds_dir}/${folder}_${name})
endforeach()
set(scenario_dictionary ${CMAKE_CURRENT_BINARY_DIR}/scenario.dict)
set(scenario_proto ${PROJECT_SOURCE_DIR}/common/scenario/igmpc/scenario/scenario.proto)
add_custom_command(
  OUTPUT ${scenario_seeds_dir}.stamp ${scenario_dictionary}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${scenario_seeds_dir}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${scenario_seeds_dir}
  ${scenario_seed_commands}
  COMMAND ${CMAKE_COMMAND} -DPROTO=${scenario_proto} -DOUT=${scenario_dictionary}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/scenario_dictionary.cmake
  COMMAND ${CMAKE_COMMAND} -E touch ${scenario_seeds_dir}.stamp
  DEPENDS ${scenario_seed_files} ${scenario_proto} scenario_dictionary.cmake
  COMMENT "Scenario fuzzer seeds and dictionary"
  VERBATIM)
add_custom_target(igmpc_scenario_fuzz_seeds ALL
                  DEPENDS ${scenario_seeds_dir}.stamp ${scenario_dictionary})

# --- dds_sample_fuzzer: seeded with a valid serialized sample of every topic ---------------------
# The fuzz support reads the generated wire types, as only the adapter otherwise does.
add_library(igmpc_fuzz_dds_support STATIC fuzz_mission.cc wire_codec.cc)
target_include_directories(igmpc_fuzz_dds_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(igmpc_fuzz_dds_support
  PUBLIC igmpc::dds igmpc_dds_types
  PRIVATE igmpc_warnings)

add_executable(dds_sample_fuzzer dds_sample_fuzzer.cc)
target_compile_options(dds_sample_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(dds_sample_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_libraries(dds_sample_fuzzer PRIVATE igmpc_fuzz_dds_support igmpc_warnings)

add_executable(igmpc_dds_sample_seeds dds_sample_seeds_main.cc)
target_link_libraries(igmpc_dds_sample_seeds PRIVATE igmpc_fuzz_dds_support igmpc_warnings)
set(dds_seeds_dir ${IGMPC_FUZZ_SEEDS_DIR}/dds_sample)
add_custom_command(
  OUTPUT ${dds_seeds_dir}.stamp
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${dds_seeds_dir}
  COMMAND igmpc_dds_sample_seeds ${dds_seeds_dir}
  COMMAND ${CMAKE_COMMAND} -E touch ${dds_seeds_dir}.stamp
  DEPENDS igmpc_dds_sample_seeds
  COMMENT "DDS sample fuzzer seeds"
  VERBATIM)
add_custom_target(igmpc_dds_fuzz_seeds ALL DEPENDS ${dds_seeds_dir}.stamp)

# Every seed once through its target: the corpora stay valid inputs that pass the oracles.
add_test(NAME ScenarioLoaderFuzzer.SeedCorpusRunsClean
         COMMAND scenario_loader_fuzzer -runs=0 ${scenario_seeds_dir})
add_test(NAME DdsSampleFuzzer.SeedCorpusRunsClean
         COMMAND dds_sample_fuzzer -runs=0 ${dds_seeds_dir})
set_tests_properties(ScenarioLoaderFuzzer.SeedCorpusRunsClean DdsSampleFuzzer.SeedCorpusRunsClean
                     PROPERTIES LABELS fuzz TIMEOUT 120)

# Inputs a fuzz target once failed on (regressions/<corpus>/, each described in its README.md):
# one test each, which passes once the finding is fixed and stays to keep it fixed.
foreach(corpus scenario_loader dds_sample)
  string(REPLACE "_" ";" words ${corpus})
  set(suite "")
  foreach(word IN LISTS words)
    string(SUBSTRING ${word} 0 1 first)
    string(TOUPPER ${first} first)
    string(SUBSTRING ${word} 1 -1 rest)
    string(APPEND suite ${first}${rest})
  endforeach()
  file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${corpus}/*)
  list(FILTER inputs EXCLUDE REGEX "README\\.md$")
  foreach(input IN LISTS inputs)
    get_filename_component(name ${input} NAME)
    add_test(NAME ${suite}Fuzzer.Regression.${name} COMMAND ${corpus}_fuzzer ${input})
    set_tests_properties(${suite}Fuzzer.Regression.${name} PROPERTIES LABELS fuzz TIMEOUT 60)
  endforeach()
endforeach()
