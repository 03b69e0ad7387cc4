# SPDX-License-Identifier: Apache-2.0
include(GoogleTest)

# libFuzzer targets (clang only): deploy/sanitize.sh builds and runs them. They keep the build
# type's optimisation: a fuzz target runs for a fixed time, so its speed is its coverage.
if(IGMPC_FUZZ)
  add_subdirectory(fuzz)
endif()

# The independent run checker (a library the stress command links too).
add_subdirectory(checker)

# The planning tests run the search templates their headers define, and brute-force references:
# they keep the build type's optimisation.
add_subdirectory(unit/planning)

# The other test files are compiled without optimisation: they spend their time in the
# libraries, which keep the build type's flags, and -O0 halves their compile time (measured:
# information_filter_test.cc 41 s -> 18 s sanitized, fault_test.cc 16 s -> 8 s Release).
add_compile_options(-O0)
# The viewer's npm Foxglove client (before system/, whose viewer tests run it).
add_subdirectory(viewer)
foreach(area unit/core unit/scenario unit/experiments unit/bench unit/refine unit/report unit/viewer
             integration system)
  add_subdirectory(${area})
endforeach()

# What deploy/sanitize.sh --scope in-process builds: every test executable whose tests run in one
# process (the unit tests and the runtime tests) and, with IGMPC_FUZZ, every fuzz target and its
# seeds.
add_custom_target(igmpc_in_process_tests)
foreach(target igmpc_core_tests igmpc_planning_tests igmpc_refine_tests igmpc_report_tests
               igmpc_scenario_tests igmpc_experiments_tests igmpc_bench_tests igmpc_runtime_tests
               igmpc_viewer_tests
               scenario_loader_fuzzer dds_sample_fuzzer
               igmpc_scenario_fuzz_seeds igmpc_dds_fuzz_seeds)
  if(TARGET ${target})
    add_dependencies(igmpc_in_process_tests ${target})
  endif()
endforeach()
