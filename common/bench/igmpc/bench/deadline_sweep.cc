// SPDX-License-Identifier: Apache-2.0
#include "igmpc/bench/deadline_sweep.h"

#include <chrono>
#include <random>
#include <stdexcept>

#include "igmpc/bench/workloads.h"
#include "igmpc/mission/objective_schedule.h"
#include "igmpc/planning/geolocation_planner.h"

namespace igmpc::bench {

DeadlineRun measureDeadlines(const GeolocationMissionConfig& config,
                             const DeadlineCase& configuration, GeolocationRefiner* refiner,
                             int steps, const StepProgress& progress) {
  if (configuration.refine && refiner == nullptr) {
    throw std::invalid_argument("measureDeadlines: refinement asked for without a refiner");
  }
  GeolocationMissionConfig mission = config;
  mission.planner.strategy = Strategy::kMpc;
  mission.planner.team_search = configuration.team_search;
  mission.planner.refine = configuration.refine;
  mission.planner.deadline_seconds = configuration.deadline;
  const GeolocationPlanner planner(geolocationPlannerConfig(mission),
                                   configuration.refine ? refiner : nullptr);
  GeolocationWorkload workload(mission);
  std::mt19937_64 random(MissionSeeds::from(mission.seed).planner);
  DeadlineRun run;
  run.configuration = configuration;
  run.load_before = loadAverage();
  Plan<double> previous;
  for (int k = 0; k < steps; ++k) {
    const Objective objective =
        objectiveAt(mission.objective_schedule, MatrixKind::kInformation, k);
    const Clock::time_point start = Clock::now();
    Deadline deadline;
    deadline.at = start + durationOf(configuration.deadline);
    const GeolocationPlanningResult result =
        planner.plan(workload.poses(), workload.belief(), objective, random, deadline, &previous);
    const double milliseconds =
        std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    DeadlineSample sample;
    sample.step = k;
    sample.milliseconds = milliseconds;
    sample.late_milliseconds = milliseconds - 1e3 * configuration.deadline;
    sample.status = result.plan.status;
    sample.refinement = result.refinement;
    sample.refinement_accepted = result.refinement_accepted;
    sample.deadline_bound = result.plan.status == PlannerStatus::kTimeout ||
                            result.refinement == RefinementStatus::kDeadline;
    run.samples.push_back(sample);
    previous = result.plan;
    workload.advance(result.plan);
    if (progress) progress(k + 1, steps);
  }
  run.load_after = loadAverage();
  return run;
}

}  // namespace igmpc::bench
