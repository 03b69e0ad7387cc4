# SPDX-License-Identifier: Apache-2.0
if(NOT IGMPC_UNIT_TESTS)
  return()
endif()
add_executable(igmpc_planning_tests
  allocation_test.cc
  branch_and_bound_test.cc
  coordinate_descent_planner_test.cc
  deadline_test.cc
  exhaustive_tree_search_test.cc
  geolocation_prediction_test.cc
  parallel_tree_search_test.cc
  geolocation_planner_test.cc
  long_term_reward_test.cc
  safe_manoeuvre_test.cc
  splam_prediction_test.cc
  symmetric_eigen3_test.cc
  tie_break_test.cc
  zone_shift_test.cc
)
# It replaces the global operator new and delete: in a unity source GCC would see the replaced
# delete inlined against what it takes for the library's new (-Wmismatched-new-delete).
set_source_files_properties(allocation_test.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(igmpc_planning_tests PRIVATE igmpc::core GTest::gtest_main igmpc_warnings)
gtest_discover_tests(igmpc_planning_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
