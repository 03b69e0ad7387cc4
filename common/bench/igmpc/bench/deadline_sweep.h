// SPDX-License-Identifier: Apache-2.0
#pragma once

// Whether planners answer by their deadline: closed-loop missions planned with a deadline at
// every step, the wall time of each planning call against it. No I/O: bench_report.h writes it
// for `igmpc bench` (docs/performance.md, "Deadlines").

#include <optional>
#include <string>
#include <vector>

#include "igmpc/bench/planning_sweep.h"
#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/planning/plan.h"
#include "igmpc/planning/plan_refiner.h"
#include "igmpc/planning/strategy.h"

namespace igmpc::bench {

/// One configuration of the deadline measurement.
struct DeadlineCase {
  int robots = 2;
  int targets = 3;
  TeamSearch team_search = TeamSearch::kExact;
  bool refine = false;    ///< Ipopt refinement after the search (the caller's refiner).
  double deadline = 0.5;  ///< [s] per step.
};

/// One planning call under a deadline.
struct DeadlineSample {
  int step = 0;
  double milliseconds = 0.0;       ///< Wall time of GeolocationPlanner::plan.
  double late_milliseconds = 0.0;  ///< milliseconds - the deadline [ms]; negative: early.
  PlannerStatus status = PlannerStatus::kInfeasible;  ///< The search's.
  std::optional<RefinementStatus> refinement;         ///< When a refinement was tried.
  bool refinement_accepted = false;
  /// The deadline ended some phase: the search timed out or the refinement was cut short.
  bool deadline_bound = false;
};

/// Every call of one configuration.
struct DeadlineRun {
  DeadlineCase configuration;
  std::vector<DeadlineSample> samples;
  std::string load_before, load_after;  ///< 1-minute load averages.
};

/// Steps the mission `config` (its UAVs, targets, horizon) for `steps` steps with the planner
/// settings of `configuration`, each step planned by GeolocationPlanner::plan under a deadline
/// of configuration.deadline set when the call starts, given the previous step's plan as the
/// in-process mission does. `refiner` is used when configuration.refine (it must then not be
/// null). The mission flies each step's plan.
DeadlineRun measureDeadlines(const GeolocationMissionConfig& config,
                             const DeadlineCase& configuration, GeolocationRefiner* refiner,
                             int steps, const StepProgress& progress = {});

}  // namespace igmpc::bench
