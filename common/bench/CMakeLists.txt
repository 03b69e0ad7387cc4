# SPDX-License-Identifier: Apache-2.0
# igmpc::bench: the benchmarks as a library: the closed-loop planning workloads, the side-by-side
# planner sweep, the deadline sweep, sample statistics, one `igmpc bench` run (BenchRun), its
# summary (exact plans agreeing, lateness, targets, tables) and its files (CSV, Markdown, SVG,
# report.html). `igmpc bench` keeps only its flags; the binaries of bench/ link it too.
add_library(igmpc_bench
  igmpc/bench/bench_report.cc
  igmpc/bench/bench_run.cc
  igmpc/bench/bench_summary.cc
  igmpc/bench/deadline_sweep.cc
  igmpc/bench/planning_sweep.cc
  igmpc/bench/sample_statistics.cc
  igmpc/bench/workloads.cc
)
add_library(igmpc::bench ALIAS igmpc_bench)
target_include_directories(igmpc_bench PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
# bench_summary.h speaks igmpc::report's ReportTable; scenario files and logging stay private.
target_link_libraries(igmpc_bench
  PUBLIC igmpc::core igmpc::report
  PRIVATE igmpc::scenario igmpc::logging $<BUILD_INTERFACE:igmpc_warnings>)
