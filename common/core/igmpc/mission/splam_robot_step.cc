// SPDX-License-Identifier: Apache-2.0
#include "igmpc/mission/splam_robot_step.h"

#include <chrono>
#include <cmath>

#include "igmpc/planning/strategy.h"

namespace igmpc {
namespace {

const Objective kReported(Measure::kTracePerRow, MatrixKind::kCovariance);

// With no feasible option at all (a zone appeared around the robot, facing its centre), the
// robot turns in place at its fastest option's rate: it goes no deeper and rotates until an
// option leads out.
UnicycleControl escapeControl(const SplamMissionConfig& config) {
  double fastest_turn = 0.0;
  for (double turn_rate : config.turn_rate_options) {
    if (std::abs(turn_rate) > std::abs(fastest_turn)) fastest_turn = turn_rate;
  }
  return {0.0, fastest_turn != 0.0 ? std::abs(fastest_turn) : 0.5};
}

}  // namespace

SplamRobotStep::SplamRobotStep(const SplamMissionConfig& config)
    : config_(config),
      motion_(config.control_noise),
      sensor_(config.sensor),
      filter_(motion_, sensor_),
      random_(MissionSeeds::from(config.seed).planner),
      fixed_{config.velocity, config.fixed_turn_rate},
      escape_(escapeControl(config)) {
  for (double turn_rate : config.turn_rate_options)
    options_.push_back({config.velocity, turn_rate});
  belief_.mean = config.initial_pose;
  belief_.covariance = config.initial_covariance;

  record_ =
      newMissionRecord(config.name, "splam", config.planner, static_cast<int>(options_.size()),
                       config.seed, config.steps, config.step_seconds, "covariance", config.area);
  record_.robots.push_back({config.robot, {}, {}, {}});
  for (const SimulatedFeature& feature : config.features) {
    record_.targets.push_back({feature.id, {feature.position.x(), feature.position.y()}, {}, {}});
  }
  record_.final_objective_name = kReported.name();
}

void SplamRobotStep::update(const std::vector<RangeBearingObservation>& observations) {
  for (const RangeBearingObservation& observation : observations) {
    record_.observations.push_back({step_,
                                    config_.robot,
                                    observation.feature,
                                    {observation.measurement(0), observation.measurement(1)}});
  }
  belief_ = filter_.update(belief_, observations);
}

void SplamRobotStep::recordState(const PlanarPose& truth) {
  record_.robots[0].poses.push_back({truth(0), truth(1), truth(2)});
  record_.robots[0].estimated_poses.push_back({belief_.mean(0), belief_.mean(1), belief_.mean(2)});
  for (TargetTrack& track : record_.targets) {
    const int index = belief_.featureIndex(track.id);
    track.estimates.push_back(
        index < 0 ? std::vector<double>{}
                  : std::vector<double>{belief_.feature(index).x(), belief_.feature(index).y()});
  }
  const Objective objective =
      objectiveAt(config_.objective_schedule, MatrixKind::kCovariance, step_);
  record_.objective_names.push_back(objective.name());
  record_.objective_values.push_back(objective.value(belief_.covariance));
}

void SplamRobotStep::start(const std::vector<RangeBearingObservation>& observations,
                           const PlanarPose& truth) {
  update(observations);
  recordState(truth);
  record_.initial_zones = zoneRecords(splamSafeRegion(belief_, config_));
}

SplamPrediction SplamRobotStep::problem() const {
  const Objective objective =
      objectiveAt(config_.objective_schedule, MatrixKind::kCovariance, step_);
  return SplamPrediction(filter_, belief_, options_, splamSafeRegion(belief_, config_), objective,
                         config_.step_seconds);
}

UnicycleControl SplamRobotStep::plan(double budget_seconds) {
  const SplamPrediction problem = this->problem();
  const auto start = Clock::now();
  plan_ = planWithStrategy(problem, config_.planner, std::span(&fixed_, 1), random_,
                           Deadline::in(budget_seconds), &plan_);
  record_.planning_seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
  recordDeadline(budget_seconds, record_.planning_seconds.back(), &record_);
  record_.horizon_steps.push_back(plan_.horizonSteps());
  record_.horizon_doublings += plan_.doublings;
  record_.planner_timeouts += plan_.status == PlannerStatus::kTimeout ? 1 : 0;
  record_.infeasible_steps += plan_.status == PlannerStatus::kInfeasible ? 1 : 0;
  const UnicycleControl control = controlOf(plan_);
  SplamPrediction::Node next;
  last_feasible_ = problem.expand(problem.root(), std::span(&control, 1), 1, &next);
  if (!last_feasible_) ++record_.constraint_violations;
  return control;
}

void SplamRobotStep::advance(const UnicycleControl& applied,
                             const std::vector<RangeBearingObservation>& observations,
                             const PlanarPose& truth) {
  record_.robots[0].controls.push_back({applied.velocity, applied.turn_rate});
  belief_ = filter_.predict(belief_, applied, config_.step_seconds);
  ++step_;
  update(observations);
  recordState(truth);
}

MissionRecord SplamRobotStep::finish() {
  for (TargetTrack& track : record_.targets) {
    const int index = belief_.featureIndex(track.id);
    if (index < 0) continue;
    const Eigen::Matrix2d block = belief_.covariance.block<2, 2>(3 + 2 * index, 3 + 2 * index);
    track.final_matrix = {block(0, 0), block(0, 1), block(1, 0), block(1, 1)};
  }
  record_.final_objective_value = kReported.value(belief_.covariance);
  record_.final_zones = zoneRecords(splamSafeRegion(belief_, config_));
  MissionRecord record = record_;
  if (step_ < config_.steps) markInterrupted(step_, &record);
  return record;
}

}  // namespace igmpc
