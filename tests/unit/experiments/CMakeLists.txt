# SPDX-License-Identifier: Apache-2.0
# igmpc_experiments_tests: the experiments library (the resumable trial runner, Table 2 with a
# refiner); the whole
# `igmpc experiment` commands are checked by tests/integration/experiment*_test.sh.
if(NOT IGMPC_UNIT_TESTS OR NOT TARGET igmpc_experiments)
  return()
endif()
add_executable(igmpc_experiments_tests paper_tables_test.cc trial_runner_test.cc)
target_compile_definitions(igmpc_experiments_tests PRIVATE IGMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(igmpc_experiments_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/scenario)
target_link_libraries(igmpc_experiments_tests PRIVATE igmpc_experiments GTest::gtest_main
                      igmpc_warnings)
gtest_discover_tests(igmpc_experiments_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
