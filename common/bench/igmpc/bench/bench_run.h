// SPDX-License-Identifier: Apache-2.0
#pragma once

// One `igmpc bench` run: what it measures (planning time per step of every planner against
// robots n, horizon N and targets m, SPLAM, the anytime planner for a large team, every planner
// under a deadline) and everything it measured (docs/performance.md). No I/O besides progress
// in the log: bench_summary.h reads a run, bench_report.h writes its files.

#include <string>
#include <vector>

#include "igmpc/bench/deadline_sweep.h"
#include "igmpc/bench/planning_sweep.h"
#include "igmpc/planning/plan_refiner.h"

namespace igmpc::bench {

/// What `igmpc bench` is asked to measure.
struct BenchSettings {
  std::string scenarios = "scenarios";  ///< Directory of the shipped scenarios.
  /// Small trees and two steps per workload (under a minute, for the tests).
  bool quick = false;
  bool deadlines_only = false;  ///< Only the deadline measurement.
  int steps = 0;                ///< Mission steps per workload; 0: the mode's default.
};

/// Everything one `igmpc bench` run measured, in the order it was measured.
struct BenchRun {
  std::string command;                         ///< The command line, for the files' headers.
  std::vector<int> robots, horizons, targets;  ///< The grid's axes.
  SweepOptions grid_options;
  std::vector<Measurement> grid;  ///< One per (n, N, m).
  Measurement splam;
  int splam_horizon = 7;
  int anytime_robots = 8, anytime_targets = 40, anytime_horizon = 5;
  double short_deadline = 1.0;  ///< [s]
  double long_deadline = 30.0;  ///< [s]
  std::vector<AnytimeStep> anytime;
  std::vector<AnytimePoint> anytime_profile;  ///< The first step under several deadlines.
  std::vector<DeadlineRun> deadlines;         ///< Every planner under a deadline.
  std::string started, finished;              ///< Local times.
};

/// Measures what `settings` asks for: unless settings.deadlines_only, the grid (n = 1 to 3,
/// N = 1 to 5, m = 3, 10, 20), SPLAM and the anytime planner (n = 8, m = 40), then every
/// planner under a deadline on generated teams, with and without refinement by `refiner`
/// (null: without refinement only). Sets every field but `command`; logs its progress.
BenchRun measureBench(const BenchSettings& settings, GeolocationRefiner* refiner);

}  // namespace igmpc::bench
