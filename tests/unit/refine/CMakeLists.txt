if(IGMPC_UNIT_TESTS)
  add_executable(igmpc_refine_tests
    geolocation_refinement_nlp_test.cc
    ipopt_geolocation_refiner_test.cc
  )
  target_link_libraries(igmpc_refine_tests PRIVATE igmpc::refine GTest::gtest_main igmpc_warnings)
  gtest_discover_tests(igmpc_refine_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endif()

# Not a test: prints solve times and acceptance rates (docs/refinement.md).
add_executable(igmpc_refine_measure refinement_measurement.cc)
target_link_libraries(igmpc_refine_measure PRIVATE igmpc::refine igmpc_warnings)
if(TARGET igmpc_scenario)
  target_link_libraries(igmpc_refine_measure PRIVATE igmpc_scenario)
  target_compile_definitions(igmpc_refine_measure PRIVATE IGMPC_REFINE_MEASURE_SCENARIO)
endif()
