// SPDX-License-Identifier: Apache-2.0
#include "fuzz_mission.h"

#include <utility>

#include "igmpc/dds/contribution_ledger.h"

namespace igmpc::fuzz {
namespace {

constexpr int kStep = 5;
const RobotId kRobot(1);

CameraObservation cameraObservation(int target, double bearing, double elevation) {
  CameraObservation observation;
  observation.step = kStep;
  observation.robot = kRobot;
  observation.target = TargetId(target);
  observation.measurement = {bearing, elevation};
  return observation;
}

}  // namespace

dds::MissionIds fuzzMissionIds() {
  dds::MissionIds ids;
  for (int robot = 0; robot < 3; ++robot) ids.robots.push_back(RobotId(robot));
  for (int target = 0; target < 6; ++target) ids.targets.push_back(TargetId(target));
  ids.steps = 40;
  return ids;
}

dds::SampleValidator fuzzValidator() {
  dds::SampleValidator validator(fuzzMissionIds());
  for (int topic = 0; topic < dds::kTopicCount; ++topic) {
    validator.setOldestStep(static_cast<dds::Topic>(topic), kFuzzOldestStep);
  }
  return validator;
}

std::vector<dds::Sample> exampleSamples() {
  std::vector<dds::Sample> samples;

  dds::StepClockSample clock;
  clock.step = kStep;
  clock.steps = fuzzMissionIds().steps;
  samples.emplace_back(clock);

  dds::UavPoseSample pose;
  pose.robot = kRobot;
  pose.step = kStep;
  pose.pose = {120.0, -40.0, 100.0, 0.5, 0.1};
  samples.emplace_back(pose);

  dds::CameraObservationsSample camera;
  camera.robot = kRobot;
  camera.step = kStep;
  camera.observations = {cameraObservation(0, 0.3, -0.6), cameraObservation(3, -1.2, -0.4)};
  samples.emplace_back(camera);

  dds::ContributionSample contribution;
  contribution.sequence_number = dds::firstSequenceNumber(kStep);
  contribution.contribution.robot = kRobot;
  contribution.contribution.target = TargetId(2);
  contribution.contribution.step = kStep;
  contribution.contribution.information << 2.0, 0.1, 0.0, 0.1, 3.0, 0.2, 0.0, 0.2, 1.0;
  contribution.contribution.information_vector = {1.0, -2.0, 0.5};
  samples.emplace_back(contribution);

  dds::DetectionSample detection;
  detection.sequence_number = dds::firstSequenceNumber(kStep) + 1;
  detection.observation = cameraObservation(4, 0.2, -0.7);
  samples.emplace_back(detection);

  dds::StepReportSample report;
  report.robot = kRobot;
  report.step = kStep;
  report.first_sequence_number = dds::firstSequenceNumber(kStep);
  report.end_sequence_number = report.first_sequence_number + 2;
  samples.emplace_back(report);

  dds::FusedEstimateSample fused;
  fused.step = kStep;
  TargetBelief first;
  first.id = TargetId(0);
  first.estimate = {100.0, 50.0, 0.0};
  first.information = Eigen::Matrix3d::Identity();
  TargetBelief second = first;
  second.id = TargetId(2);
  second.estimate = {-30.0, 80.0, 1.0};
  fused.belief = GeolocationBelief({first, second});
  samples.emplace_back(std::move(fused));

  dds::PlanSample plan;
  plan.robot = kRobot;
  plan.step = kStep;
  plan.rolls = {0.1, -0.2, 0.0};
  samples.emplace_back(plan);

  dds::CommandSample command;
  command.robot = kRobot;
  command.step = kStep;
  command.roll = 0.1;
  samples.emplace_back(command);

  dds::HeartbeatSample heartbeat;
  heartbeat.role = dds::Role::kAgent;
  heartbeat.robot = kRobot;
  heartbeat.step = kStep;
  heartbeat.state = dds::NodeState::kRunning;
  heartbeat.scenario = "geolocation_paper";
  samples.emplace_back(heartbeat);

  dds::PlanarPoseTruthSample truth;
  truth.robot = RobotId(0);
  truth.step = kStep;
  truth.pose = {1.0, 2.0, 0.3};
  samples.emplace_back(truth);

  dds::RangeBearingObservationsSample ranges;
  ranges.robot = RobotId(0);
  ranges.step = kStep;
  ranges.observations = {{TargetId(1), {5.0, 0.2}}, {TargetId(5), {12.0, -0.4}}};
  samples.emplace_back(ranges);

  dds::UnicycleCommandSample unicycle;
  unicycle.robot = RobotId(0);
  unicycle.step = kStep;
  unicycle.control = {1.0, 0.1};
  samples.emplace_back(unicycle);

  return samples;
}

}  // namespace igmpc::fuzz
