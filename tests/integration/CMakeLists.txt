# SPDX-License-Identifier: Apache-2.0
# Integration tests: whole missions in one process, and the experiment commands end to end.
add_executable(igmpc_integration_tests
  mission_test.cc
  plateau_test.cc
  recursive_feasibility_test.cc
)
target_compile_definitions(igmpc_integration_tests PRIVATE
                           IGMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(igmpc_integration_tests PRIVATE igmpc::core igmpc::scenario
                      GTest::gtest_main igmpc_warnings)
gtest_discover_tests(igmpc_integration_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration)

add_test(NAME ExperimentCommands.ReducedTablesProduceConsistentFiles
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiment_test.sh $<TARGET_FILE:igmpc>
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(ExperimentCommands.ReducedTablesProduceConsistentFiles PROPERTIES
                     LABELS integration TIMEOUT 600)

# What experiments do with their directory under a full disk, a read-only file system, a
# hand-cut results.csv and a second experiment on the same --out (docs/reliability.md).
foreach(case_and_name
        "full-disk;FullDiskStopsTheRunAndLosesNoRow"
        "read-only;ReadOnlyDirectoryIsRefusedAndLeftUnchanged"
        "damaged;DamagedLastRowIsSetAsideAndItsTrialRerun"
        "lock;SecondExperimentOnOneDirectoryIsRefused")
  list(GET case_and_name 0 case)
  list(GET case_and_name 1 name)
  add_test(NAME ExperimentFiles.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/experiment_files_test.sh $<TARGET_FILE:igmpc>
                   ${PROJECT_SOURCE_DIR} ${case})
  set_tests_properties(ExperimentFiles.${name} PROPERTIES LABELS integration TIMEOUT 120)
endforeach()

add_test(NAME BenchCommand.QuickRunWritesFilesAndExactPlannersAgree
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_test.sh $<TARGET_FILE:igmpc> ${PROJECT_SOURCE_DIR})
set_tests_properties(BenchCommand.QuickRunWritesFilesAndExactPlannersAgree PROPERTIES
                     LABELS integration TIMEOUT 300)
