# SPDX-License-Identifier: Apache-2.0
# igmpc_bench_tests: the bench summary on hand-made runs (exact planners agreeing, lateness under
# a deadline); the whole `igmpc bench` command is checked by tests/integration/bench_test.sh.
if(NOT IGMPC_UNIT_TESTS OR NOT TARGET igmpc_bench)
  return()
endif()
add_executable(igmpc_bench_tests bench_summary_test.cc)
target_link_libraries(igmpc_bench_tests PRIVATE igmpc::bench GTest::gtest_main igmpc_warnings)
gtest_discover_tests(igmpc_bench_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
