# SPDX-License-Identifier: Apache-2.0
# Benchmarks: Google Benchmark micro-benchmarks of the planner's inner pieces, and planning time
# per step of every planner variant on closed-loop missions (docs/performance.md).
find_package(benchmark REQUIRED)

add_executable(igmpc_micro_benchmarks micro_benchmarks.cc)
target_link_libraries(igmpc_micro_benchmarks PRIVATE igmpc::bench igmpc::core
                      benchmark::benchmark igmpc_warnings)
target_compile_definitions(igmpc_micro_benchmarks PRIVATE
                           IGMPC_SCENARIO_DIRECTORY="${PROJECT_SOURCE_DIR}/scenarios")

add_executable(igmpc_planning_benchmark planning_benchmark.cc)
target_link_libraries(igmpc_planning_benchmark PRIVATE igmpc::bench igmpc::core
                      igmpc::report CLI11::CLI11 Threads::Threads igmpc_warnings)
target_compile_definitions(igmpc_planning_benchmark PRIVATE
                           IGMPC_SCENARIO_DIRECTORY="${PROJECT_SOURCE_DIR}/scenarios")

# The planner stress run: random scenarios, every strategy, each run checked by the independent
# checker of tests/checker (docs/performance.md, "Stress"). Needs the test tree for the checker.
if(TARGET igmpc_run_checker)
  add_executable(igmpc_stress stress_main.cc stress_scenarios.cc)
  target_link_libraries(igmpc_stress PRIVATE igmpc::bench igmpc_run_checker igmpc::core
                        igmpc::scenario igmpc::report igmpc::refine igmpc::logging CLI11::CLI11
                        Threads::Threads igmpc_warnings)
  if(IGMPC_BUILD_TESTS)
    add_test(NAME Stress.RandomScenariosAreFlownWithinEveryConstraint
             COMMAND igmpc_stress --runs 48 --steps 60 --seed 20261221 --threads 2
                     --out ${CMAKE_BINARY_DIR}/stress-test)
    set_tests_properties(Stress.RandomScenariosAreFlownWithinEveryConstraint PROPERTIES
                         LABELS integration TIMEOUT 600)
  endif()
endif()
