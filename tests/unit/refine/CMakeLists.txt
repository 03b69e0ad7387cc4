# SPDX-License-Identifier: Apache-2.0
if(IGMPC_UNIT_TESTS)
  add_executable(igmpc_refine_tests
    geolocation_refinement_nlp_test.cc
    ipopt_geolocation_refiner_test.cc
    observation_reach_test.cc
    refinement_tnlp_test.cc
  )
  # refinement_tnlp_test.cc drives the internal Ipopt adapter directly.
  target_link_libraries(igmpc_refine_tests PRIVATE igmpc::refine igmpc::logging PkgConfig::IPOPT
                        GTest::gtest_main igmpc_warnings)
  gtest_discover_tests(igmpc_refine_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endif()

# Not a test: prints solve times and acceptance rates (docs/refinement.md).
add_executable(igmpc_refine_measure refinement_measurement.cc)
target_link_libraries(igmpc_refine_measure PRIVATE igmpc::refine igmpc_warnings)
if(TARGET igmpc_scenario)
  target_link_libraries(igmpc_refine_measure PRIVATE igmpc_scenario)
  target_compile_definitions(igmpc_refine_measure PRIVATE IGMPC_REFINE_MEASURE_SCENARIO)
endif()

# Not a test: what Ipopt does when a callback asks it to stop (docs/refinement.md, "Deadline").
add_executable(igmpc_ipopt_stop_measure ipopt_stop_measurement.cc)
target_link_libraries(igmpc_ipopt_stop_measure PRIVATE PkgConfig::IPOPT igmpc_warnings)
