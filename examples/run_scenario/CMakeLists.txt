# SPDX-License-Identifier: Apache-2.0
# A project that loads a scenario shipped with an installed igmpc and flies its mission:
#   cmake -S examples/run_scenario -B build-example -DCMAKE_PREFIX_PATH=/where/igmpc/is
#   cmake --build build-example && build-example/run_scenario [SCENARIO] [STEPS]
cmake_minimum_required(VERSION 3.25)
project(igmpc_run_scenario LANGUAGES CXX)

find_package(igmpc 0.2 REQUIRED COMPONENTS core scenario)

add_executable(run_scenario run_scenario.cc)
target_compile_features(run_scenario PRIVATE cxx_std_20)
target_link_libraries(run_scenario PRIVATE igmpc::core igmpc::scenario)
# The package says where its data is: the default scenario is the shipped paper mission.
target_compile_definitions(run_scenario PRIVATE
                           IGMPC_EXAMPLE_SCENARIO="${igmpc_DATA_DIR}/scenarios/geolocation_paper.textproto")
