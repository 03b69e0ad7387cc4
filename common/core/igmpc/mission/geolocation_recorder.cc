// SPDX-License-Identifier: Apache-2.0
#include "igmpc/mission/geolocation_recorder.h"

#include <algorithm>

#include "igmpc/mission/geolocation_mission.h"

namespace igmpc {
namespace {

ConstraintAudit auditOf(const GeolocationMissionConfig& config) {
  std::vector<RobotId> robots;
  std::vector<UavModel> models;
  for (const GeolocationUavConfig& uav : config.uavs) {
    robots.push_back(uav.id);
    models.emplace_back(uav.model);
  }
  return ConstraintAudit(std::move(robots), std::move(models), config.step_seconds);
}

std::vector<Eigen::Matrix3d> informationBlocks(const GeolocationBelief& belief) {
  std::vector<Eigen::Matrix3d> blocks;
  for (const TargetBelief& target : belief.targets()) blocks.push_back(target.information);
  return blocks;
}

}  // namespace

GeolocationRecorder::GeolocationRecorder(const GeolocationMissionConfig& config)
    : config_(config),
      record_(newMissionRecord(
          config.name, "geolocation", config.planner,
          config.uavs.empty() ? 0 : static_cast<int>(config.uavs[0].roll_options.size()),
          config.seed, config.steps, config.step_seconds, "information", config.area)),
      audit_(auditOf(config)),
      zone_steps_(intermediateZoneSteps(config.steps)) {
  for (const GeolocationUavConfig& uav : config.uavs)
    record_.robots.push_back({uav.id, {}, {}, {}});
  for (const GeolocationTargetConfig& target : config.targets) {
    record_.targets.push_back(
        {target.id, {target.position.x(), target.position.y(), target.position.z()}, {}, {}});
  }
  record_.final_objective_name =
      Objective(config.objective_schedule.front().measure, MatrixKind::kInformation).name();
}

void GeolocationRecorder::recordState(int step, const std::vector<UavPose>& poses,
                                      const GeolocationBelief& belief) {
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const UavPose& pose = poses[i];
    record_.robots[i].poses.push_back({pose.x, pose.y, pose.altitude, pose.heading, pose.roll});
  }
  for (TargetTrack& track : record_.targets) {
    const TargetBelief* target = belief.find(track.id);
    track.estimates.push_back(target == nullptr
                                  ? std::vector<double>{}
                                  : std::vector<double>{target->estimate.x(), target->estimate.y(),
                                                        target->estimate.z()});
  }
  const Objective objective =
      objectiveAt(config_.objective_schedule, MatrixKind::kInformation, step);
  const std::vector<Eigen::Matrix3d> blocks = informationBlocks(belief);
  record_.objective_names.push_back(objective.name());
  record_.objective_values.push_back(objective.value(std::span<const Eigen::Matrix3d>(blocks)));
}

PlanningSummary planningSummary(const GeolocationPlanningResult& result, double seconds) {
  return {seconds,
          result.plan.horizonSteps(),
          result.plan.doublings,
          result.plan.status == PlannerStatus::kTimeout,
          result.plan.status == PlannerStatus::kInfeasible,
          result.refinement_tried,
          result.refinement_accepted};
}

void GeolocationRecorder::recordPlanning(const GeolocationPlanningResult& result, double seconds) {
  recordPlanning(planningSummary(result, seconds));
}

void GeolocationRecorder::recordPlanning(const PlanningSummary& planning) {
  record_.planning_seconds.push_back(planning.seconds);
  record_.horizon_steps.push_back(planning.horizon_steps);
  record_.horizon_doublings += planning.doublings;
  record_.planner_timeouts += planning.timeout ? 1 : 0;
  record_.infeasible_steps += planning.infeasible ? 1 : 0;
  record_.refinements_tried += planning.refinement_tried ? 1 : 0;
  record_.refinements_accepted += planning.refinement_accepted ? 1 : 0;
}

void GeolocationRecorder::recordUnplanned(int step) {
  recordPlanning(PlanningSummary{});
  record_.unplanned_steps.push_back(step);
}

void GeolocationRecorder::recordMissing(int step) { record_.missing_steps.push_back(step); }

void GeolocationRecorder::recordConstraints(int step, const std::vector<UavPose>& poses,
                                            const std::vector<double>& controls,
                                            const SafeRegion& region) {
  audit_.audit(step, poses, controls, region);
}

void GeolocationRecorder::recordDeadline(double budget_seconds, double planning_seconds) {
  igmpc::recordDeadline(budget_seconds, planning_seconds, &record_);
}

void GeolocationRecorder::recordControls(const std::vector<double>& rolls) {
  for (std::size_t i = 0; i < rolls.size(); ++i) record_.robots[i].controls.push_back({rolls[i]});
}

void GeolocationRecorder::recordObservations(const std::vector<CameraObservation>& observations) {
  for (const CameraObservation& observation : observations) {
    record_.observations.push_back({observation.step,
                                    observation.robot,
                                    observation.target,
                                    {observation.measurement(0), observation.measurement(1)}});
  }
}

void GeolocationRecorder::recordInitialZones(const SafeRegion& region) {
  record_.initial_zones = zoneRecords(region);
}

void GeolocationRecorder::recordZones(int step, const SafeRegion& region) {
  if (std::find(zone_steps_.begin(), zone_steps_.end(), step) == zone_steps_.end()) return;
  record_.intermediate_zones.push_back({step, zoneRecords(region)});
}

MissionRecord GeolocationRecorder::finish(const GeolocationBelief& belief,
                                          const SafeRegion& final_region) {
  for (TargetTrack& track : record_.targets) {
    const TargetBelief* target = belief.find(track.id);
    if (target == nullptr) continue;
    track.final_matrix.clear();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) track.final_matrix.push_back(target->information(r, c));
    }
  }
  const std::vector<Eigen::Matrix3d> blocks = informationBlocks(belief);
  record_.final_objective_value =
      Objective(config_.objective_schedule.front().measure, MatrixKind::kInformation)
          .value(std::span<const Eigen::Matrix3d>(blocks));
  record_.final_zones = zoneRecords(final_region);
  record_.constraint_violations = audit_.violatingSteps();
  record_.violations = audit_.counts();
  record_.violation_events = audit_.events();
  return std::move(record_);
}

}  // namespace igmpc
