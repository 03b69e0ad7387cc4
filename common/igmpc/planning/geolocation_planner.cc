#include "igmpc/planning/geolocation_planner.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "igmpc/core/error.h"
#include "igmpc/planning/zone_shift.h"

namespace igmpc {
namespace {

/// Kept in hand by the strategy's search at the deadline [s], or this share of the budget.
constexpr double kSearchMargin = 1e-3;
constexpr double kSearchMarginShare = 0.005;

}  // namespace

GeolocationPlanner::GeolocationPlanner(GeolocationPlannerConfig config,
                                       GeolocationRefiner* refiner)
    : config_(std::move(config)), refiner_(refiner) {
  if (config_.fixed_rolls.size() != config_.uavs.size()) {
    throw InvalidArgument("GeolocationPlanner: one fixed roll per UAV expected");
  }
  if (const std::string error = config_.settings.validate(); !error.empty()) {
    throw InvalidArgument("GeolocationPlanner: " + error);
  }
}

SafeRegion GeolocationPlanner::safeRegion(const GeolocationBelief& belief) const {
  std::vector<NoGoZone> zones;
  for (const TargetBelief& target : belief.targets()) {
    zones.push_back(NoGoZone::fromCovariance(target.id, target.estimate.head<2>(),
                                             target.covariance().topLeftCorner<2, 2>(),
                                             config_.safety_distance));
  }
  return SafeRegion(config_.area, std::move(zones));
}

SafeRegion GeolocationPlanner::planningRegion(const std::vector<UavPose>& poses,
                                              const GeolocationBelief& belief) const {
  SafeRegion region = safeRegion(belief);
  if (!(config_.zone_shift_sigmas > 0.0)) return region;
  return widenedForNextUpdate(
      region, nextUpdateShiftStddev(config_.uavs, poses, belief, config_.step_seconds),
      config_.zone_shift_sigmas, poses);
}

std::vector<double> GeolocationPlanner::firstControls(const GeolocationPlanningResult& result,
                                                      const std::vector<UavPose>& poses) const {
  if (!result.plan.empty()) return result.plan.controls.front();
  std::vector<double> controls;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const std::vector<double>& options = config_.uavs[i].roll_options;
    double best = options.front();
    for (double option : options) {
      if (std::abs(option - poses[i].roll) < std::abs(best - poses[i].roll)) best = option;
    }
    controls.push_back(best);
  }
  return controls;
}

std::vector<double> GeolocationPlanner::safeFallback(const std::vector<UavPose>& poses,
                                                     const GeolocationBelief& belief) const {
  // Constraints bind each UAV alone, so each takes its first option that is feasible and leaves
  // an escape, or else the option nearest its current roll.
  const SafeRegion region = planningRegion(poses, belief);
  std::vector<double> controls;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const GeolocationPrediction alone({config_.uavs[i]}, {poses[i]}, belief, region,
                                      Objective(Measure::kTrace, MatrixKind::kInformation),
                                      config_.step_seconds, config_.arc_samples);
    const std::vector<double>& options = config_.uavs[i].roll_options;
    double chosen = options.front();
    for (double option : options) {
      if (std::abs(option - poses[i].roll) < std::abs(chosen - poses[i].roll)) chosen = option;
    }
    // The options first; if none keeps clear (an estimate update can move a zone next to the
    // UAV), every admissible roll within the bank limit, steepest last, so a UAV turns harder
    // than its options rather than enter a zone.
    std::vector<double> candidates = options;
    const double bank_limit = config_.uavs[i].model.parameters().bank_limit;
    constexpr int kRollSamples = 12;  // per side of level
    for (int k = 0; k <= kRollSamples; ++k) {
      const double roll = bank_limit * k / kRollSamples;
      candidates.push_back(roll);
      if (k > 0) candidates.push_back(-roll);
    }
    GeolocationPrediction::Node next;
    bool viable_found = false;
    std::optional<double> feasible;
    for (double candidate : candidates) {
      if (!alone.expand(alone.root(), std::span(&candidate, 1), 1, &next)) continue;
      if (alone.viable(next)) {
        chosen = candidate;
        viable_found = true;
        break;
      }
      if (!feasible) feasible = candidate;
    }
    if (!viable_found && feasible) chosen = *feasible;
    controls.push_back(chosen);
  }
  return controls;
}

bool GeolocationPlanner::feasibleStep(const std::vector<UavPose>& poses,
                                      const GeolocationBelief& belief,
                                      const std::vector<double>& controls) const {
  const GeolocationPrediction problem(config_.uavs, poses, belief, safeRegion(belief),
                                      Objective(Measure::kTrace, MatrixKind::kInformation),
                                      config_.step_seconds, config_.arc_samples);
  GeolocationPrediction::Node next;
  return problem.expand(problem.root(), controls, 1, &next);
}

GeolocationPlanningResult GeolocationPlanner::plan(const std::vector<UavPose>& poses,
                                                   const GeolocationBelief& belief,
                                                   const Objective& objective,
                                                   std::mt19937_64& random,
                                                   const Deadline& deadline,
                                                   const Plan<double>* previous_plan) const {
  const GeolocationPrediction problem(config_.uavs, poses, belief, planningRegion(poses, belief),
                                      objective, config_.step_seconds, config_.arc_samples);
  GeolocationPlanningResult result;
  if (config_.settings.strategy == Strategy::kMpc &&
      config_.settings.team_search == TeamSearch::kCoordinateDescent) {
    CoordinateDescentOptions options;
    options.decisions = config_.settings.horizon;
    options.max_doublings = config_.settings.max_doublings;
    CoordinateDescentResult team =
        CoordinateDescentPlanner(options).solve(problem, deadline, previous_plan);
    result.plan = std::move(team.plan);
    result.team_search_status = team.status;
    result.team_search_rounds = team.rounds;
  } else {
    // The search ends early enough for what may follow it in time (the safety fallback for
    // every UAV, the check of the previous plan): it keeps in hand what coordinate descent
    // does, max(1 ms, 0.5% of the budget).
    const double budget = deadline.secondsLeft();
    const Deadline search_deadline =
        std::isfinite(budget)
            ? deadline.earlier(std::max(kSearchMargin, kSearchMarginShare * budget))
            : deadline;
    result.plan = planWithStrategy(problem, config_.settings, std::span(config_.fixed_rolls),
                                   random, search_deadline, previous_plan);
  }
  // No plan (none feasible, or none found by the deadline): the safety fallback's one step.
  const bool searched = !result.plan.empty();
  if (!searched) result.plan.controls.push_back(safeFallback(poses, belief));
  result.seed_score = result.plan.score;
  const bool refinable = config_.settings.refine && refiner_ != nullptr && searched &&
                         config_.settings.strategy == Strategy::kMpc &&
                         result.plan.status != PlannerStatus::kInfeasible;
  if (!refinable) return result;
  result.refinement_tried = true;
  RefinementOutcome outcome = refiner_->refine(problem, result.plan, deadline);
  result.refinement_status = outcome.solver_status;
  result.refinement = outcome.status;
  if (!outcome.controls) return result;
  // Accept only on the true objective with every hard constraint (Section 3.3.2), ending in a
  // state from which the UAVs can keep clear, as the EETS demands of its own leaves.
  const auto node = problem.rollout(*outcome.controls);
  if (!node || !problem.viable(*node)) return result;
  const double refined_score = problem.score(*node);
  if (refined_score >= result.plan.score) {
    result.plan.controls = *outcome.controls;
    result.plan.score = refined_score;
    result.refinement_accepted = true;
  }
  return result;
}

}  // namespace igmpc
