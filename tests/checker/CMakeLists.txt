# SPDX-License-Identifier: Apache-2.0
# The independent checker of geolocation run records: its own turn, camera, filter replay and
# zones (no library model code), used by the stress command (bench/stress_main.cc) and the tests.
find_package(nlohmann_json 3 REQUIRED)
add_library(igmpc_run_checker STATIC geolocation_run_checker.cc mission_spec.cc)
target_include_directories(igmpc_run_checker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# mission_spec.cc copies the numbers of a loaded config: it needs the core's config types only.
target_link_libraries(igmpc_run_checker PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                      igmpc::core PRIVATE igmpc_warnings)

# The checker's own tests: a clean mission passes, and each broken promise is seen.
add_executable(igmpc_checker_tests checker_test.cc)
target_compile_definitions(igmpc_checker_tests PRIVATE IGMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(igmpc_checker_tests PRIVATE igmpc_run_checker igmpc::scenario
                      GTest::gtest_main igmpc_warnings)
gtest_discover_tests(igmpc_checker_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS integration)
