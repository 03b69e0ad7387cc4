// SPDX-License-Identifier: Apache-2.0
#include "igmpc/mission/geolocation_fusion_centre.h"

#include <chrono>

namespace igmpc {

GeolocationFusionCentre::GeolocationFusionCentre(const GeolocationMissionConfig& config,
                                                 GeolocationRefiner* refiner)
    : config_(config),
      planner_(geolocationPlannerConfig(config), refiner),
      belief_(initialGeolocationBelief(config)),
      random_(MissionSeeds::from(config.seed).planner),
      recorder_(config) {}

void GeolocationFusionCentre::start(const std::vector<UavPose>& poses) {
  recorder_.recordState(step_, poses, belief_);
  if (step_ == 0) recorder_.recordInitialZones(planner_.safeRegion(belief_));
}

GeolocationFusionCentre::PlannedStep GeolocationFusionCentre::plan(
    const std::vector<UavPose>& poses, double budget_seconds, const std::atomic<bool>* cancel) {
  const Objective objective =
      objectiveAt(config_.objective_schedule, MatrixKind::kInformation, step_);
  PlannedStep planned;
  planned.budget_seconds = budget_seconds;
  const auto start = Clock::now();
  planned.result = planner_.plan(poses, belief_, objective, random_,
                                 Deadline::in(budget_seconds).cancelledBy(cancel), &previous_);
  previous_ = planned.result.plan;
  planned.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  planned.controls = planner_.firstControls(planned.result, poses);
  return planned;
}

TeamStepOutput GeolocationFusionCentre::teamOutput(
    const std::vector<UavPose>& poses, const std::vector<CameraObservation>& observations) const {
  TeamStepOutput team;
  for (std::size_t i = 0; i < config_.uavs.size(); ++i) {
    const RobotId id = config_.uavs[i].id;
    const BearingElevationCamera& camera = planner_.config().uavs[i].camera;
    team.views[id] = {&camera, poses[i]};
    std::vector<CameraObservation> own;
    for (const CameraObservation& observation : observations) {
      if (observation.robot == id) own.push_back(observation);
    }
    RobotStepOutput output = robotStepOutput(camera, poses[i], belief_, own);
    team.contributions.insert(team.contributions.end(), output.contributions.begin(),
                              output.contributions.end());
    team.detections.insert(team.detections.end(), output.detections.begin(),
                           output.detections.end());
  }
  return team;
}

void GeolocationFusionCentre::advance(const GeolocationStepRecord& record,
                                      const TeamStepOutput& team) {
  const SafeRegion region = planner_.safeRegion(belief_);  // the zones the step was planned in
  belief_ =
      fuseStep(belief_, team.contributions, team.detections, team.views, config_.initialisation);
  std::vector<double> applied;
  for (const UavPose& pose : record.next_poses) applied.push_back(pose.roll);
  if (record.planned) {
    recorder_.recordPlanning(record.planning);
  } else {
    recorder_.recordUnplanned(record.step);
  }
  recorder_.recordConstraints(record.step, record.poses, applied, region);
  recorder_.recordZones(record.step, region);
  recorder_.recordDeadline(record.budget_seconds, record.planning.seconds);
  recorder_.recordControls(applied);
  recorder_.recordObservations(record.observations);
  recorder_.recordState(record.step + 1, record.next_poses, belief_);
  step_ = record.step + 1;
}

MissionRecord GeolocationFusionCentre::finish() {
  MissionRecord record = recorder_.finish(belief_, planner_.safeRegion(belief_));
  if (step_ < config_.steps) markInterrupted(step_, &record);
  return record;
}

}  // namespace igmpc
