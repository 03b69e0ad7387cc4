// SPDX-License-Identifier: Apache-2.0
#include "igmpc/planning/geolocation_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "igmpc/core/error.h"
#include "igmpc/planning/zone_shift.h"

namespace igmpc {
namespace {

/// Kept in hand by the strategy's search at the deadline [s], or this share of the budget.
constexpr double kSearchMargin = 1e-3;
constexpr double kSearchMarginShare = 0.005;

}  // namespace

GeolocationPlanner::GeolocationPlanner(GeolocationPlannerConfig config, GeolocationRefiner* refiner)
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

namespace {

/// UAV `uav`'s controls of `plan` step by step (each decision held for its hold_steps).
std::vector<double> stepControls(const Plan<double>& plan, std::size_t uav) {
  std::vector<double> rolls;
  for (const std::vector<double>& joint : plan.controls) {
    if (uav >= joint.size()) return {};
    rolls.insert(rolls.end(), std::max(plan.hold_steps, 1), joint[uav]);
  }
  return rolls;
}

}  // namespace

std::vector<double> GeolocationPlanner::lastResort(std::span<const GeolocationPrediction> alone,
                                                   int steps, const Deadline& deadline) const {
  // The options first; if none keeps clear (an estimate update can move a zone next to the UAV),
  // a sweep of the admissible rolls, steepest last, so a UAV turns harder than its options
  // rather than enter a zone.
  const UavPose& pose = alone.front().root().poses.front();
  const std::span<const double> options = alone.front().options(0);
  // The admissible rolls of this step (bank and roll-rate limits), 25 of them, level first.
  const UavParameters& limits = alone.front().uavs().front().model.parameters();
  const double low = std::max(-limits.bank_limit, pose.roll - limits.roll_rate_limit);
  const double high = std::min(limits.bank_limit, pose.roll + limits.roll_rate_limit);
  constexpr int kRollSamples = 24;
  std::vector<double> sweep;
  for (int k = 0; k <= kRollSamples; ++k) sweep.push_back(low + (high - low) * k / kRollSamples);
  std::stable_sort(sweep.begin(), sweep.end(),
                   [](double a, double b) { return std::abs(a) < std::abs(b); });
  std::vector<double> candidates(options.begin(), options.end());
  candidates.insert(candidates.end(), sweep.begin(), sweep.end());
  // Viable in the first region that has such a roll; the feasible ones of each region, in order.
  GeolocationPrediction::Node next;
  std::array<std::vector<double>, 2> feasible;
  for (std::size_t r = 0; r < alone.size(); ++r) {
    for (double candidate : candidates) {
      if (!alone[r].expand(alone[r].root(), std::span(&candidate, 1), 1, &next)) continue;
      if (alone[r].viable(next)) return {candidate};
      feasible[r].push_back(candidate);
    }
  }
  // None ends where a loiter is: the escape (escapeManoeuvre: a few steps that leave every zone
  // the UAV is in without leaving the area, to a clear loiter), else the first feasible roll from
  // where one leads, else the first feasible. The searches of this step share one budget, which
  // ends at the deadline.
  GeolocationPrediction::EscapeBudget budget;
  budget.deadline = deadline;
  for (const GeolocationPrediction& problem : alone) {
    if (auto escape = problem.escapeManoeuvre(0, steps, &budget)) return *escape;
  }
  for (std::size_t r = 0; r < alone.size(); ++r) {
    for (double candidate : feasible[r]) {
      if (auto escape = alone[r].escapeAfter(0, candidate, steps, &budget)) return *escape;
    }
  }
  for (const std::vector<double>& rolls : feasible) {
    if (!rolls.empty()) return {rolls.front()};
  }
  // Nothing keeps every constraint: the rolls ranked by how deep the step goes into a zone of the
  // paper's region beyond the start's depth plus how far it goes out of the area beyond the
  // start's distance [m], sampled 16 times along the arc; the first that leaves a way out, else
  // the least violating.
  const GeolocationPrediction& paper = alone.back();
  const UavModel& model = paper.uavs().front().model;
  const double step_seconds = paper.stepSeconds();
  auto violation = [&](const UavPose& at) {
    const Eigen::Vector2d point(at.x, at.y);
    double depth = 0.0;
    for (const NoGoZone& zone : paper.safeRegion().zones()) {
      depth = std::max(depth, zone.radius - (point - zone.centre).norm());
    }
    return depth + paper.safeRegion().area().distanceOutside(point);
  };
  const double start = violation(pose);
  std::vector<std::pair<double, double>> ranked;  // (violation, roll)
  for (double candidate : candidates) {
    if (!model.admissible(pose, candidate)) continue;
    double worst = 0.0;
    constexpr int kSamples = 16;
    for (int s = 1; s <= kSamples; ++s) {
      const UavPose at = model.propagate(pose, candidate, step_seconds * s / kSamples);
      worst = std::max(worst, violation(at) - start);
    }
    ranked.emplace_back(worst, candidate);
  }
  // Stable: among equal violations the candidates' order (options, then level first).
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [worst, candidate] : ranked) {
    if (auto escape = paper.escapeAfter(0, candidate, steps, &budget)) return *escape;
  }
  // admissible: the sweep spans this step's admissible range
  return {ranked.empty() ? sweep.front() : ranked.front().second};
}

Plan<double> GeolocationPlanner::safeFallback(const std::vector<UavPose>& poses,
                                              const GeolocationBelief& belief,
                                              const Plan<double>* previous_plan,
                                              const Deadline& deadline) const {
  // Constraints bind each UAV alone, so each UAV takes the first of: what remains of its part of
  // the previous plan, if it is still clear and ends where a loiter is (the plan that made this
  // state safe); the shortest safe manoeuvre (GeolocationPrediction::safeManoeuvre) against the
  // planning region, then against the paper's zones; the last resort.
  const std::array<SafeRegion, 2> regions = {planningRegion(poses, belief), safeRegion(belief)};
  const int steps = std::max(config_.settings.horizon, 1);
  const Objective objective(Measure::kTrace, MatrixKind::kInformation);
  std::vector<std::vector<double>> per_uav;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    std::vector<GeolocationPrediction> alone;
    for (const SafeRegion& region : regions) {
      alone.emplace_back(std::vector<PlanningUav>{config_.uavs[i]}, std::vector<UavPose>{poses[i]},
                         belief, region, objective, config_.step_seconds, config_.arc_samples);
    }
    std::vector<double> rolls;
    if (previous_plan != nullptr) {
      std::vector<double> remaining = stepControls(*previous_plan, i);
      if (!remaining.empty()) remaining.erase(remaining.begin());
      std::vector<std::vector<double>> controls;
      for (double roll : remaining) controls.push_back({roll});
      const auto end = controls.empty() ? std::nullopt : alone.front().rollout(controls);
      if (end && alone.front().viable(*end)) rolls = std::move(remaining);
    }
    for (std::size_t r = 0; r < alone.size() && rolls.empty(); ++r) {
      rolls = alone[r].safeManoeuvre(0, steps).value_or(std::vector<double>{});
    }
    if (rolls.empty()) rolls = lastResort(alone, steps, deadline);
    per_uav.push_back(std::move(rolls));
  }
  std::size_t length = 0;
  for (const std::vector<double>& rolls : per_uav) length = std::max(length, rolls.size());
  Plan<double> plan;
  for (std::size_t t = 0; t < length; ++t) {
    std::vector<double> joint;
    for (const std::vector<double>& rolls : per_uav) {
      joint.push_back(rolls[std::min(t, rolls.size() - 1)]);  // the shorter ones hold their last
    }
    plan.controls.push_back(std::move(joint));
  }
  return plan;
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

TeamSearch GeolocationPlanner::teamSearch() const {
  if (config_.settings.team_search != TeamSearch::kAuto) return config_.settings.team_search;
  double joint_options = 1.0;
  for (const PlanningUav& uav : config_.uavs) {
    joint_options *= static_cast<double>(uav.roll_options.size());
  }
  return joint_options <= kExactJointOptions ? TeamSearch::kExact : TeamSearch::kCoordinateDescent;
}

GeolocationPlanningResult GeolocationPlanner::plan(
    const std::vector<UavPose>& poses, const GeolocationBelief& belief, const Objective& objective,
    std::mt19937_64& random, const Deadline& deadline, const Plan<double>* previous_plan) const {
  GeolocationPrediction problem(config_.uavs, poses, belief, planningRegion(poses, belief),
                                objective, config_.step_seconds, config_.arc_samples);
  const Strategy strategy = config_.settings.strategy;
  const TeamSearch search = teamSearch();
  // The exact MPC only: greedy is the paper's baseline, coordinate descent has its own.
  if (config_.settings.tie_break && strategy == Strategy::kMpc && search == TeamSearch::kExact &&
      hasPlateaus(objective)) {
    problem.setPlateauTieBreak(true);
  }
  // Likewise the long-term reward: a third rank of the exact search's plans.
  if (config_.settings.long_term_reward.enabled && strategy == Strategy::kMpc &&
      search == TeamSearch::kExact) {
    problem.setLongTermReward(config_.settings.long_term_reward.discount);
  }
  GeolocationPlanningResult result;
  if ((strategy == Strategy::kMpc || strategy == Strategy::kGreedy) &&
      search == TeamSearch::kCoordinateDescent) {
    CoordinateDescentOptions options;
    options.decisions = strategy == Strategy::kGreedy ? 1 : config_.settings.horizon;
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
  // No plan of the full horizon (none feasible, or none found by the deadline): the safety
  // fallback, never the prefix of an infeasible plan (it may lead where no continuation is safe).
  const bool searched = !result.plan.empty() && result.plan.status != PlannerStatus::kInfeasible;
  if (!searched) {
    Plan<double> fallback = safeFallback(poses, belief, previous_plan, deadline);
    result.plan.controls = std::move(fallback.controls);
    result.plan.options.clear();
    result.plan.hold_steps = 1;
  }
  result.seed_score = result.plan.score;
  const bool refinable = config_.settings.refine && refiner_ != nullptr && searched &&
                         config_.settings.strategy == Strategy::kMpc;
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
