# SPDX-License-Identifier: Apache-2.0
# igmpc_experiments: the paper's experiments as a library: trial specifications, the resumable
# trial runner (results.csv), metric extraction, aggregation into Table 1 and Table 2, the
# paper's reference numbers and the experiment report. `igmpc experiment` keeps only its flags.
add_library(igmpc_experiments igmpc/experiments/paper_tables.cc igmpc/experiments/trial_runner.cc)
target_include_directories(igmpc_experiments PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(igmpc_experiments
  PUBLIC igmpc::core
  PRIVATE igmpc::scenario igmpc::report igmpc::logging igmpc_build_info
          $<BUILD_INTERFACE:igmpc_warnings>)
