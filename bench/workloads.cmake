# SPDX-License-Identifier: Apache-2.0
# igmpc_bench_workloads: the closed-loop planning workloads and the side-by-side planner sweep,
# shared by the benchmark binaries in bench/ and by `igmpc bench` (services/cli). Both include
# this file (services/ comes first in the build); the first include defines the target.
if(NOT TARGET igmpc_bench_workloads)
  add_library(igmpc_bench_workloads STATIC
    ${CMAKE_CURRENT_LIST_DIR}/deadline_sweep.cc
    ${CMAKE_CURRENT_LIST_DIR}/planning_sweep.cc
    ${CMAKE_CURRENT_LIST_DIR}/sample_statistics.cc
    ${CMAKE_CURRENT_LIST_DIR}/workloads.cc
  )
  target_include_directories(igmpc_bench_workloads PUBLIC ${CMAKE_CURRENT_LIST_DIR})
  target_link_libraries(igmpc_bench_workloads PUBLIC igmpc::core PRIVATE igmpc::scenario
                        igmpc_warnings)
endif()
