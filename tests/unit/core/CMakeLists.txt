add_executable(igmpc_core_tests
  smoke_test.cc
)
target_link_libraries(igmpc_core_tests PRIVATE igmpc::core GTest::gtest_main igmpc_warnings)
gtest_discover_tests(igmpc_core_tests DISCOVERY_TIMEOUT 60)
