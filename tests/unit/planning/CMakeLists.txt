add_executable(igmpc_planning_tests
  exhaustive_tree_search_test.cc
)
target_link_libraries(igmpc_planning_tests PRIVATE igmpc::core GTest::gtest_main igmpc_warnings)
gtest_discover_tests(igmpc_planning_tests DISCOVERY_TIMEOUT 60)
