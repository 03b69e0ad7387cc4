// SPDX-License-Identifier: Apache-2.0
#pragma once

// Planning time per step of every planner variant, measured side by side on closed-loop missions:
// at every step each variant is given the same problem, one after the other, so the ratios hold
// on a busy machine. No I/O: bench_report.h writes it for `igmpc bench`.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "igmpc/bench/sample_statistics.h"
#include "igmpc/bench/workloads.h"
#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/planning/coordinate_descent_planner.h"
#include "igmpc/planning/plan.h"

namespace igmpc::bench {

/// The planners compared.
enum class Variant {
  kNaiveRollouts,   ///< Every joint sequence rolled out from the root on its own.
  kExhaustiveTree,  ///< The plain EETS (search tables, no pruning), one thread.
  kExhaustiveTreeTwoThreads,
  kBranchAndBound,  ///< The EETS with branch and bound (the default planner).
  kBranchAndBoundTwoThreads,
  kCoordinateDescent,  ///< CoordinateDescentPlanner, no deadline (not exact).
};

std::string variantName(Variant variant);
/// All but coordinate descent return the exact optimum, the same plan bit for bit.
bool isExact(Variant variant);

/// One planning call.
struct StepSample {
  int step = 0;               ///< Mission step (0-based).
  double milliseconds = 0.0;  ///< Wall clock of the call.
  std::int64_t nodes = 0;     ///< Nodes expanded (single steps for the naive rollouts).
  double score = 0.0;         ///< The plan's predicted objective (-infinity without a plan).
  PlannerStatus status = PlannerStatus::kInfeasible;
};

/// Every call of one variant in one measurement.
struct VariantRun {
  Variant variant = Variant::kBranchAndBound;
  std::vector<StepSample> samples;
};

/// What one measurement poses: n robots, horizon N and m targets (SPLAM: one robot, m features).
struct Workload {
  std::string section;  ///< "geolocation" or "splam".
  int robots = 0;
  int horizon = 0;
  int targets = 0;
  double sequences = 0.0;  ///< (Nw)^(N n): leaves of the joint tree.
};

struct Measurement {
  Workload workload;
  std::vector<VariantRun> runs;
  std::string load_before;  ///< 1-minute load average when it started ("unknown" if unreadable).
  std::string load_after;
};

struct SweepOptions {
  int steps = 10;      ///< Mission steps measured; the mission follows branch and bound's plan.
  int slow_steps = 4;  ///< The first steps, on which the naive rollouts and plain trees also run.
  double max_naive_sequences = 59049.0;  ///< Naive rollouts only up to this many sequences.
  double max_tree_sequences = 1.5e7;     ///< Plain trees only up to this many sequences.
};

/// Called after each measured step with (step + 1, steps).
using StepProgress = std::function<void(int done, int steps)>;

/// Steps the geolocation mission `config` (N = config.planner.horizon) and at every step runs
/// every variant that fits the options on that step's problem. Coordinate descent is given the
/// plan the mission executed at the previous step, as a mission would.
Measurement measureGeolocation(const GeolocationMissionConfig& config, const SweepOptions& options,
                               const StepProgress& progress = {});

/// The same for SPLAM (naive rollouts, the tree on one and two threads; no bound exists), after
/// warming the mission up with N = 3 until every feature is mapped or `warm_up_steps` passed.
Measurement measureSplam(const SplamMissionConfig& config, int horizon, int warm_up_steps,
                         const SweepOptions& options, const StepProgress& progress = {});

/// One step of the anytime comparison: the same problem planned with a short and a long deadline.
struct AnytimeStep {
  double short_milliseconds = 0.0;
  double long_milliseconds = 0.0;
  CoordinateDescentResult short_result;
  CoordinateDescentResult long_result;
  /// log det of the predicted information at the root and at the end of each plan: what the
  /// tie-break gathers while min eig is flat (every target must be seen to raise it).
  double root_log_det = 0.0;
  double short_log_det = 0.0;
  double long_log_det = 0.0;
};

/// Steps the mission `config` with coordinate descent under `short_deadline` [s] (the mission
/// follows that plan, and each step is seeded by the previous one's), and plans every step again
/// under `long_deadline` [s] from the same seed.
std::vector<AnytimeStep> measureAnytime(const GeolocationMissionConfig& config,
                                        double short_deadline, double long_deadline, int steps,
                                        const StepProgress& progress = {});

/// The anytime planner on one problem under one deadline.
struct AnytimePoint {
  double deadline = 0.0;  ///< [s]
  double milliseconds = 0.0;
  CoordinateDescentResult result;
  double log_det_gain = 0.0;  ///< log det of the plan's predicted information over the root's.
};

/// The first step of the mission `config` planned by coordinate descent under each deadline [s]
/// (no previous plan): the objective reached against the time allowed.
std::vector<AnytimePoint> anytimeProfile(const GeolocationMissionConfig& config,
                                         const std::vector<double>& deadlines);

/// The 1-minute load average of the machine, or "unknown".
std::string loadAverage();

}  // namespace igmpc::bench
