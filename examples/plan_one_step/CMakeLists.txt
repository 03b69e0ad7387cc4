# SPDX-License-Identifier: Apache-2.0
# A project that uses an installed igmpc's core alone (Eigen only: no files, no DDS):
#   cmake -S examples/plan_one_step -B build-example -DCMAKE_PREFIX_PATH=/where/igmpc/is
#   cmake --build build-example && build-example/plan_one_step
cmake_minimum_required(VERSION 3.25)
project(igmpc_plan_one_step LANGUAGES CXX)

find_package(igmpc 0.2 REQUIRED COMPONENTS core)

add_executable(plan_one_step plan_one_step.cc)
target_compile_features(plan_one_step PRIVATE cxx_std_20)
target_link_libraries(plan_one_step PRIVATE igmpc::core)
