// SPDX-License-Identifier: Apache-2.0
#include "fuzz_mission.h"

#include <utility>

#include "igmpc/runtime/contribution_ledger.h"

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

runtime::MissionIds fuzzMissionIds() {
  runtime::MissionIds ids;
  for (int robot = 0; robot < 3; ++robot) ids.robots.push_back(RobotId(robot));
  for (int target = 0; target < 6; ++target) ids.targets.push_back(TargetId(target));
  ids.steps = 40;
  return ids;
}

runtime::SampleValidator fuzzValidator() {
  runtime::SampleValidator validator(fuzzMissionIds());
  for (int topic = 0; topic < runtime::kTopicCount; ++topic) {
    validator.setOldestStep(static_cast<runtime::Topic>(topic), kFuzzOldestStep);
  }
  return validator;
}

std::vector<runtime::Sample> exampleSamples() {
  std::vector<runtime::Sample> samples;

  runtime::StepClockSample clock;
  clock.step = kStep;
  clock.steps = fuzzMissionIds().steps;
  samples.emplace_back(clock);

  runtime::UavPoseSample pose;
  pose.robot = kRobot;
  pose.step = kStep;
  pose.pose = {120.0, -40.0, 100.0, 0.5, 0.1};
  samples.emplace_back(pose);

  runtime::CameraObservationsSample camera;
  camera.robot = kRobot;
  camera.step = kStep;
  camera.observations = {cameraObservation(0, 0.3, -0.6), cameraObservation(3, -1.2, -0.4)};
  samples.emplace_back(camera);

  runtime::ContributionSample contribution;
  contribution.sequence_number = runtime::firstSequenceNumber(kStep);
  contribution.contribution.robot = kRobot;
  contribution.contribution.target = TargetId(2);
  contribution.contribution.step = kStep;
  contribution.contribution.information << 2.0, 0.1, 0.0, 0.1, 3.0, 0.2, 0.0, 0.2, 1.0;
  contribution.contribution.information_vector = {1.0, -2.0, 0.5};
  samples.emplace_back(contribution);

  runtime::DetectionSample detection;
  detection.sequence_number = runtime::firstSequenceNumber(kStep) + 1;
  detection.observation = cameraObservation(4, 0.2, -0.7);
  samples.emplace_back(detection);

  runtime::StepReportSample report;
  report.robot = kRobot;
  report.step = kStep;
  report.first_sequence_number = runtime::firstSequenceNumber(kStep);
  report.end_sequence_number = report.first_sequence_number + 2;
  samples.emplace_back(report);

  runtime::FusedEstimateSample fused;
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

  runtime::PlanSample plan;
  plan.robot = kRobot;
  plan.step = kStep;
  plan.rolls = {0.1, -0.2, 0.0};
  samples.emplace_back(plan);

  runtime::CommandSample command;
  command.robot = kRobot;
  command.step = kStep;
  command.roll = 0.1;
  samples.emplace_back(command);

  runtime::HeartbeatSample heartbeat;
  heartbeat.role = runtime::Role::kAgent;
  heartbeat.robot = kRobot;
  heartbeat.step = kStep;
  heartbeat.state = runtime::NodeState::kRunning;
  heartbeat.scenario = "geolocation_paper";
  samples.emplace_back(heartbeat);

  runtime::PlanarPoseTruthSample truth;
  truth.robot = RobotId(0);
  truth.step = kStep;
  truth.pose = {1.0, 2.0, 0.3};
  samples.emplace_back(truth);

  runtime::RangeBearingObservationsSample ranges;
  ranges.robot = RobotId(0);
  ranges.step = kStep;
  ranges.observations = {{TargetId(1), {5.0, 0.2}}, {TargetId(5), {12.0, -0.4}}};
  samples.emplace_back(ranges);

  runtime::UnicycleCommandSample unicycle;
  unicycle.robot = RobotId(0);
  unicycle.step = kStep;
  unicycle.control = {1.0, 0.1};
  samples.emplace_back(unicycle);

  return samples;
}

}  // namespace igmpc::fuzz
