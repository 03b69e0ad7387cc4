include(GoogleTest)

add_executable(igmpc_unit_tests
  unit/smoke_test.cc
)
target_link_libraries(igmpc_unit_tests PRIVATE igmpc::core GTest::gtest_main igmpc_warnings)
gtest_discover_tests(igmpc_unit_tests DISCOVERY_TIMEOUT 60)
