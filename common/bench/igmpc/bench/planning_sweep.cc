// SPDX-License-Identifier: Apache-2.0
#include "igmpc/bench/planning_sweep.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <type_traits>

#include "igmpc/planning/exhaustive_tree_search.h"

namespace igmpc::bench {
namespace {

double millisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// (Nw)^(N n) for the problem's option counts.
template <typename Problem>
double sequenceCount(const Problem& problem, int horizon) {
  double count = 1.0;
  for (int i = 0; i < problem.robotCount(); ++i) {
    count *= std::pow(static_cast<double>(problem.options(i).size()), horizon);
  }
  return count;
}

TreeSearchOptions treeOptions(Variant variant, int horizon, int max_doublings) {
  TreeSearchOptions options;
  options.decisions = horizon;
  options.max_doublings = max_doublings;
  options.branch_and_bound =
      variant == Variant::kBranchAndBound || variant == Variant::kBranchAndBoundTwoThreads;
  options.threads =
      variant == Variant::kExhaustiveTreeTwoThreads || variant == Variant::kBranchAndBoundTwoThreads
          ? 2
          : 1;
  return options;
}

bool slow(Variant variant) {
  return variant == Variant::kNaiveRollouts || variant == Variant::kExhaustiveTree ||
         variant == Variant::kExhaustiveTreeTwoThreads;
}

/// The variants that fit a problem of `sequences` leaves.
std::vector<Variant> variantsFor(double sequences, const SweepOptions& options, bool team) {
  std::vector<Variant> variants;
  if (sequences <= options.max_naive_sequences) variants.push_back(Variant::kNaiveRollouts);
  if (sequences <= options.max_tree_sequences) {
    variants.push_back(Variant::kExhaustiveTree);
    variants.push_back(Variant::kExhaustiveTreeTwoThreads);
  }
  if (team) {
    variants.push_back(Variant::kBranchAndBound);
    variants.push_back(Variant::kBranchAndBoundTwoThreads);
    variants.push_back(Variant::kCoordinateDescent);
  }
  return variants;
}

template <typename Problem>
Plan<typename Problem::Control> planWith(Variant variant, const Problem& problem, int horizon,
                                         int max_doublings,
                                         const Plan<typename Problem::Control>* previous) {
  if (variant == Variant::kNaiveRollouts) return naiveRollouts(problem, horizon, max_doublings);
  if constexpr (std::is_same_v<Problem, GeolocationPrediction>) {
    if (variant == Variant::kCoordinateDescent) {
      CoordinateDescentOptions options;
      options.decisions = horizon;
      options.max_doublings = max_doublings;
      return CoordinateDescentPlanner(options).solve(problem, Deadline::never(), previous).plan;
    }
  }
  return ExhaustiveTreeSearch<Problem>(treeOptions(variant, horizon, max_doublings))
      .solve(problem, Deadline::never());
}

/// Runs the variants on `steps` steps of `workload`; the mission follows the first variant's
/// plan among branch and bound, then the plain tree (both exact).
template <typename Mission>
std::vector<VariantRun> runSteps(Mission& mission, const std::vector<Variant>& variants,
                                 int horizon, int max_doublings, const SweepOptions& options,
                                 const StepProgress& progress) {
  std::vector<VariantRun> runs;
  for (Variant variant : variants) runs.push_back({variant, {}});
  using Problem = std::decay_t<decltype(mission.problem())>;
  using Control = typename Problem::Control;
  std::optional<Plan<Control>> executed;
  for (int step = 0; step < options.steps; ++step) {
    const Problem problem = mission.problem();
    std::optional<Plan<Control>> follow;
    for (VariantRun& run : runs) {
      if (slow(run.variant) && step >= options.slow_steps) continue;
      const Clock::time_point start = Clock::now();
      const Plan<Control> plan =
          planWith(run.variant, problem, horizon, max_doublings, executed ? &*executed : nullptr);
      StepSample sample;
      sample.step = step;
      sample.milliseconds = millisecondsSince(start);
      sample.nodes = plan.nodes_expanded;
      sample.score = plan.empty() ? -std::numeric_limits<double>::infinity() : plan.score;
      sample.status = plan.status;
      run.samples.push_back(sample);
      const bool preferred = run.variant == Variant::kBranchAndBound ||
                             (run.variant == Variant::kExhaustiveTree && !follow);
      if (preferred) follow = plan;
    }
    executed = follow;
    mission.advance(follow ? *follow : Plan<Control>());
    if (progress) progress(step + 1, options.steps);
  }
  return runs;
}

}  // namespace

std::string variantName(Variant variant) {
  switch (variant) {
    case Variant::kNaiveRollouts:
      return "naive rollouts";
    case Variant::kExhaustiveTree:
      return "exhaustive tree";
    case Variant::kExhaustiveTreeTwoThreads:
      return "exhaustive tree (2 threads)";
    case Variant::kBranchAndBound:
      return "branch and bound";
    case Variant::kBranchAndBoundTwoThreads:
      return "branch and bound (2 threads)";
    case Variant::kCoordinateDescent:
      return "coordinate descent";
  }
  return "unknown";
}

bool isExact(Variant variant) { return variant != Variant::kCoordinateDescent; }

Measurement measureGeolocation(const GeolocationMissionConfig& config, const SweepOptions& options,
                               const StepProgress& progress) {
  Measurement measurement;
  GeolocationWorkload mission(config);
  const int horizon = config.planner.horizon;
  measurement.workload = {"geolocation", static_cast<int>(config.uavs.size()), horizon,
                          static_cast<int>(config.targets.size()),
                          sequenceCount(mission.problem(), horizon)};
  measurement.load_before = loadAverage();
  measurement.runs = runSteps(mission, variantsFor(measurement.workload.sequences, options, true),
                              horizon, config.planner.max_doublings, options, progress);
  measurement.load_after = loadAverage();
  return measurement;
}

Measurement measureSplam(const SplamMissionConfig& config, int horizon, int warm_up_steps,
                         const SweepOptions& options, const StepProgress& progress) {
  Measurement measurement;
  SplamWorkload mission(config);
  mission.warmUp(static_cast<int>(config.features.size()), 3, warm_up_steps);
  measurement.workload = {"splam", 1, horizon, mission.mappedFeatures(),
                          sequenceCount(mission.problem(), horizon)};
  measurement.load_before = loadAverage();
  measurement.runs = runSteps(mission, variantsFor(measurement.workload.sequences, options, false),
                              horizon, config.planner.max_doublings, options, progress);
  measurement.load_after = loadAverage();
  return measurement;
}

std::vector<AnytimeStep> measureAnytime(const GeolocationMissionConfig& config,
                                        double short_deadline, double long_deadline, int steps,
                                        const StepProgress& progress) {
  GeolocationWorkload mission(config);
  CoordinateDescentOptions options;
  options.decisions = config.planner.horizon;
  options.max_doublings = config.planner.max_doublings;
  const CoordinateDescentPlanner planner(options);
  std::vector<AnytimeStep> measured;
  std::optional<Plan<double>> previous;
  for (int step = 0; step < steps; ++step) {
    const GeolocationPrediction problem = mission.problem();
    const Plan<double>* seed = previous ? &*previous : nullptr;
    AnytimeStep sample;
    Clock::time_point start = Clock::now();
    sample.short_result = planner.solve(problem, Deadline::in(short_deadline), seed);
    sample.short_milliseconds = millisecondsSince(start);
    start = Clock::now();
    sample.long_result = planner.solve(problem, Deadline::in(long_deadline), seed);
    sample.long_milliseconds = millisecondsSince(start);
    const Objective log_det(Measure::kLogDeterminant, MatrixKind::kInformation);
    auto logDetAfter = [&](const Plan<double>& plan) {
      return log_det.value(
          std::span<const Eigen::Matrix3d>(problem.rollout(plan.controls)->information));
    };
    sample.root_log_det =
        log_det.value(std::span<const Eigen::Matrix3d>(problem.root().information));
    sample.short_log_det = logDetAfter(sample.short_result.plan);
    sample.long_log_det = logDetAfter(sample.long_result.plan);
    previous = sample.short_result.plan;
    mission.advance(sample.short_result.plan);
    measured.push_back(std::move(sample));
    if (progress) progress(step + 1, steps);
  }
  return measured;
}

std::vector<AnytimePoint> anytimeProfile(const GeolocationMissionConfig& config,
                                         const std::vector<double>& deadlines) {
  const GeolocationWorkload mission(config);
  const GeolocationPrediction problem = mission.problem();
  CoordinateDescentOptions options;
  options.decisions = config.planner.horizon;
  options.max_doublings = config.planner.max_doublings;
  const CoordinateDescentPlanner planner(options);
  const Objective log_det(Measure::kLogDeterminant, MatrixKind::kInformation);
  const double root = log_det.value(std::span<const Eigen::Matrix3d>(problem.root().information));
  std::vector<AnytimePoint> points;
  for (double deadline : deadlines) {
    AnytimePoint point;
    point.deadline = deadline;
    const Clock::time_point start = Clock::now();
    point.result = planner.solve(problem, Deadline::in(deadline));
    point.milliseconds = millisecondsSince(start);
    point.log_det_gain = log_det.value(std::span<const Eigen::Matrix3d>(
                             problem.rollout(point.result.plan.controls)->information)) -
                         root;
    points.push_back(std::move(point));
  }
  return points;
}

std::string loadAverage() {
  std::ifstream file("/proc/loadavg");
  std::string first;
  file >> first;
  return first.empty() ? "unknown" : first;
}

}  // namespace igmpc::bench
