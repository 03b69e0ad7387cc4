include(GoogleTest)

# One test executable per area; each area's folder owns its CMakeLists.txt.
foreach(area unit/core unit/planning unit/scenario unit/refine unit/report integration system)
  add_subdirectory(${area})
endforeach()

# libFuzzer targets (clang only): deploy/sanitize.sh builds and runs them.
if(IGMPC_FUZZ)
  add_subdirectory(fuzz)
endif()

# What deploy/sanitize.sh --scope unit builds: every unit test executable and, with IGMPC_FUZZ,
# every fuzz target and its seeds.
add_custom_target(igmpc_unit_tests)
foreach(target igmpc_core_tests igmpc_planning_tests igmpc_refine_tests igmpc_report_tests
               igmpc_scenario_tests scenario_loader_fuzzer dds_sample_fuzzer
               igmpc_scenario_fuzz_seeds igmpc_dds_fuzz_seeds)
  if(TARGET ${target})
    add_dependencies(igmpc_unit_tests ${target})
  endif()
endforeach()
