// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

#include "deadline_sweep.h"
#include "planning_sweep.h"

namespace igmpc::cli {

/// Everything one `igmpc bench` run measured, in the order it was measured.
struct BenchRun {
  std::string command;                         ///< The command line, for the files' headers.
  std::vector<int> robots, horizons, targets;  ///< The grid's axes.
  bench::SweepOptions grid_options;
  std::vector<bench::Measurement> grid;  ///< One per (n, N, m).
  bench::Measurement splam;
  int splam_horizon = 7;
  int anytime_robots = 8, anytime_targets = 40, anytime_horizon = 5;
  double short_deadline = 1.0;  ///< [s]
  double long_deadline = 30.0;  ///< [s]
  std::vector<bench::AnytimeStep> anytime;
  std::vector<bench::AnytimePoint> anytime_profile;  ///< The first step under several deadlines.
  std::vector<bench::DeadlineRun> deadlines;         ///< Every planner under a deadline.
  std::string started, finished;                     ///< Local times.
};

/// Plans of exact variants that differ from branch and bound's (or the plain tree's) at the same
/// step: objective or status. Zero when the exact planners agree, as they must.
int exactMismatches(const BenchRun& run);

/// How far past its deadline a planner answered, at most, over every call of the deadline
/// measurement [ms] (negative: all early; NaN: none measured).
double maxDeadlineLateness(const BenchRun& run);

/// Writes DIR/bench.csv (one row per workload and planner), DIR/plans.csv (one row per planning
/// call), DIR/deadlines.csv (one row per planning call under a deadline), DIR/bench.md, the SVG
/// figures and DIR/report.html; returns the Markdown text.
std::string writeBenchReport(const BenchRun& run, const std::string& directory);

}  // namespace igmpc::cli
