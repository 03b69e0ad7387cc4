# Integration tests: whole missions in one process, and the experiment commands end to end.
add_executable(igmpc_integration_tests
  mission_test.cc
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

add_test(NAME BenchCommand.QuickRunWritesFilesAndExactPlannersAgree
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_test.sh $<TARGET_FILE:igmpc> ${PROJECT_SOURCE_DIR})
set_tests_properties(BenchCommand.QuickRunWritesFilesAndExactPlannersAgree PROPERTIES
                     LABELS integration TIMEOUT 300)
