// SPDX-License-Identifier: Apache-2.0
#include "igmpc/dds/msg_conversions.h"

#include <string>

#include "igmpc/core/error.h"
#include "igmpc/runtime/invalid_sample.h"

namespace igmpc::dds {
namespace {

// The robot of a heartbeat that has none (the simulator's, the coordinator's) on the wire.
constexpr std::int32_t kNoRobotOnTheWire = -1;

void requireAtMost(std::size_t size, std::size_t bound, const char* what) {
  if (size > bound) {
    throw InvalidArgument(std::string("toMsg: ") + what + ": at most " + std::to_string(bound) +
                          " elements fit the wire type, got " + std::to_string(size));
  }
}

void requireSize(std::size_t size, std::size_t expected, const char* what) {
  if (size != expected) {
    throw runtime::InvalidSample(runtime::DropReason::kWrongSize,
                                 std::string(what) + ": expected " + std::to_string(expected) +
                                     " numbers, got " + std::to_string(size));
  }
}

void requireWithinBound(std::size_t size, std::size_t bound, const char* what) {
  if (size > bound) {
    throw runtime::InvalidSample(runtime::DropReason::kWrongSize,
                                 std::string(what) + ": at most " + std::to_string(bound) +
                                     " elements, got " + std::to_string(size));
  }
}

std::vector<double> rowMajor(const Eigen::Matrix3d& matrix) {
  std::vector<double> numbers;
  numbers.reserve(9);
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 3; ++column) numbers.push_back(matrix(row, column));
  }
  return numbers;
}

Eigen::Matrix3d fromRowMajor(const std::vector<double>& numbers) {
  Eigen::Matrix3d matrix;
  for (int row = 0; row < 3; ++row) {
    for (int column = 0; column < 3; ++column) matrix(row, column) = numbers[3 * row + column];
  }
  return matrix;
}

}  // namespace

msg::StepClock toMsg(const runtime::StepClockSample& sample) {
  msg::StepClock message;
  message.step(sample.step);
  message.steps(sample.steps);
  message.finished(sample.finished);
  message.real_time(sample.real_time);
  return message;
}

runtime::StepClockSample fromMsg(const msg::StepClock& message) {
  return {message.step(), message.steps(), message.finished(), message.real_time()};
}

msg::UavPose toMsg(const runtime::UavPoseSample& sample) {
  msg::UavPose message;
  message.robot(sample.robot.value);
  message.step(sample.step);
  message.x(sample.pose.x);
  message.y(sample.pose.y);
  message.altitude(sample.pose.altitude);
  message.heading(sample.pose.heading);
  message.roll(sample.pose.roll);
  return message;
}

runtime::UavPoseSample fromMsg(const msg::UavPose& message) {
  runtime::UavPoseSample sample;
  sample.robot = RobotId(message.robot());
  sample.step = message.step();
  sample.pose = {message.x(), message.y(), message.altitude(), message.heading(), message.roll()};
  return sample;
}

msg::CameraObservations toMsg(const runtime::CameraObservationsSample& sample) {
  requireAtMost(sample.observations.size(), wire::kMaxTargets, "camera observations");
  msg::CameraObservations message;
  message.robot(sample.robot.value);
  message.step(sample.step);
  for (const CameraObservation& observation : sample.observations) {
    if (observation.robot != sample.robot || observation.step != sample.step) {
      throw InvalidArgument("toMsg: every camera observation must carry the sample's robot " +
                            std::to_string(sample.robot.value) + " and step " +
                            std::to_string(sample.step));
    }
    msg::CameraMeasurement measurement;
    measurement.target(observation.target.value);
    measurement.bearing(observation.measurement(0));
    measurement.elevation(observation.measurement(1));
    message.measurements().push_back(measurement);
  }
  return message;
}

runtime::CameraObservationsSample fromMsg(const msg::CameraObservations& message) {
  requireWithinBound(message.measurements().size(), wire::kMaxTargets, "camera observations");
  runtime::CameraObservationsSample sample;
  sample.robot = RobotId(message.robot());
  sample.step = message.step();
  for (const msg::CameraMeasurement& measurement : message.measurements()) {
    CameraObservation observation;
    observation.step = sample.step;
    observation.robot = sample.robot;
    observation.target = TargetId(measurement.target());
    observation.measurement = {measurement.bearing(), measurement.elevation()};
    sample.observations.push_back(observation);
  }
  return sample;
}

msg::InformationContribution toMsg(const runtime::ContributionSample& sample) {
  msg::InformationContribution message;
  const InformationContribution& contribution = sample.contribution;
  message.robot(contribution.robot.value);
  message.step(contribution.step);
  message.sequence_number(sample.sequence_number);
  message.target(contribution.target.value);
  message.information(rowMajor(contribution.information));
  message.information_vector({contribution.information_vector(0),
                              contribution.information_vector(1),
                              contribution.information_vector(2)});
  return message;
}

runtime::ContributionSample fromMsg(const msg::InformationContribution& message) {
  requireSize(message.information().size(), 9, "contribution information");
  requireSize(message.information_vector().size(), 3, "contribution information_vector");
  runtime::ContributionSample sample;
  sample.sequence_number = message.sequence_number();
  InformationContribution& contribution = sample.contribution;
  contribution.robot = RobotId(message.robot());
  contribution.step = message.step();
  contribution.target = TargetId(message.target());
  contribution.information = fromRowMajor(message.information());
  const std::vector<double>& vector = message.information_vector();
  contribution.information_vector = {vector[0], vector[1], vector[2]};
  return sample;
}

msg::Detection toMsg(const runtime::DetectionSample& sample) {
  msg::Detection message;
  message.robot(sample.observation.robot.value);
  message.step(sample.observation.step);
  message.sequence_number(sample.sequence_number);
  message.target(sample.observation.target.value);
  message.bearing(sample.observation.measurement(0));
  message.elevation(sample.observation.measurement(1));
  message.x(sample.pose.x);
  message.y(sample.pose.y);
  message.altitude(sample.pose.altitude);
  message.heading(sample.pose.heading);
  message.roll(sample.pose.roll);
  return message;
}

runtime::DetectionSample fromMsg(const msg::Detection& message) {
  runtime::DetectionSample sample;
  sample.sequence_number = message.sequence_number();
  sample.observation.step = message.step();
  sample.observation.robot = RobotId(message.robot());
  sample.observation.target = TargetId(message.target());
  sample.observation.measurement = {message.bearing(), message.elevation()};
  sample.pose = {message.x(), message.y(), message.altitude(), message.heading(), message.roll()};
  return sample;
}

msg::StepReport toMsg(const runtime::StepReportSample& sample) {
  msg::StepReport message;
  message.robot(sample.robot.value);
  message.step(sample.step);
  message.first_sequence_number(sample.first_sequence_number);
  message.end_sequence_number(sample.end_sequence_number);
  return message;
}

runtime::StepReportSample fromMsg(const msg::StepReport& message) {
  return {RobotId(message.robot()), message.step(), message.first_sequence_number(),
          message.end_sequence_number()};
}

msg::FusedEstimate toMsg(const runtime::FusedEstimateSample& sample) {
  requireAtMost(sample.belief.size(), wire::kMaxTargets, "fused estimate targets");
  msg::FusedEstimate message;
  message.step(sample.step);
  message.standby(sample.standby);
  for (const TargetBelief& target : sample.belief.targets()) {
    msg::TargetEstimate estimate;
    estimate.target(target.id.value);
    estimate.x(target.estimate.x());
    estimate.y(target.estimate.y());
    estimate.z(target.estimate.z());
    estimate.information(rowMajor(target.information));
    message.targets().push_back(estimate);
  }
  return message;
}

runtime::FusedEstimateSample fromMsg(const msg::FusedEstimate& message) {
  requireWithinBound(message.targets().size(), wire::kMaxTargets, "fused estimate targets");
  std::vector<TargetBelief> targets;
  for (const msg::TargetEstimate& estimate : message.targets()) {
    requireSize(estimate.information().size(), 9, "fused estimate information");
    TargetBelief target;
    target.id = TargetId(estimate.target());
    target.estimate = {estimate.x(), estimate.y(), estimate.z()};
    target.information = fromRowMajor(estimate.information());
    targets.push_back(target);
  }
  runtime::FusedEstimateSample sample;
  sample.step = message.step();
  sample.standby = message.standby();
  try {
    sample.belief = GeolocationBelief(std::move(targets));
  } catch (const InvalidArgument& error) {
    throw runtime::InvalidSample(runtime::DropReason::kInconsistent,
                                 std::string("fused estimate: ") + error.what());
  }
  return sample;
}

msg::Plan toMsg(const runtime::PlanSample& sample) {
  requireAtMost(sample.rolls.size(), runtime::kMaxPlanSteps, "plan rolls");
  msg::Plan message;
  message.robot(sample.robot.value);
  message.step(sample.step);
  message.rolls(sample.rolls);
  message.standby(sample.standby);
  return message;
}

runtime::PlanSample fromMsg(const msg::Plan& message) {
  requireWithinBound(message.rolls().size(), runtime::kMaxPlanSteps, "plan rolls");
  if (message.rolls().empty()) {
    throw runtime::InvalidSample(runtime::DropReason::kWrongSize,
                                 "plan rolls: expected at least one, got none");
  }
  return {RobotId(message.robot()), message.step(), message.rolls(), message.standby()};
}

msg::Command toMsg(const runtime::CommandSample& sample) {
  msg::Command message;
  message.robot(sample.robot.value);
  message.step(sample.step);
  message.roll(sample.roll);
  message.fallback(sample.fallback);
  return message;
}

runtime::CommandSample fromMsg(const msg::Command& message) {
  return {RobotId(message.robot()), message.step(), message.roll(), message.fallback()};
}

msg::Heartbeat toMsg(const runtime::HeartbeatSample& sample) {
  requireAtMost(sample.scenario.size(), wire::kMaxNameLength, "heartbeat scenario name");
  msg::Heartbeat message;
  message.role(static_cast<msg::Role>(sample.role));
  message.robot(sample.robot ? sample.robot->value : kNoRobotOnTheWire);
  message.step(sample.step);
  message.state(static_cast<msg::NodeState>(sample.state));
  message.scenario(sample.scenario);
  message.connected(sample.connected);
  message.instance(sample.instance);
  message.joined_at_step(sample.joined_at_step);
  return message;
}

runtime::HeartbeatSample fromMsg(const msg::Heartbeat& message) {
  if (message.role() > msg::ROLE_STANDBY_COORDINATOR || message.state() > msg::NODE_STOPPING) {
    throw runtime::InvalidSample(runtime::DropReason::kUnknownId,
                                 "heartbeat: unknown role or state");
  }
  runtime::HeartbeatSample sample;
  sample.role = static_cast<runtime::Role>(message.role());
  if (message.robot() != kNoRobotOnTheWire) sample.robot = RobotId(message.robot());
  sample.step = message.step();
  sample.state = static_cast<runtime::NodeState>(message.state());
  sample.scenario = message.scenario().to_string();
  sample.connected = message.connected();
  sample.instance = message.instance();
  sample.joined_at_step = message.joined_at_step();
  return sample;
}

msg::PlanarPoseTruth toMsg(const runtime::PlanarPoseTruthSample& sample) {
  msg::PlanarPoseTruth message;
  message.robot(sample.robot.value);
  message.step(sample.step);
  message.x(sample.pose(0));
  message.y(sample.pose(1));
  message.heading(sample.pose(2));
  return message;
}

runtime::PlanarPoseTruthSample fromMsg(const msg::PlanarPoseTruth& message) {
  return {RobotId(message.robot()), message.step(),
          PlanarPose(message.x(), message.y(), message.heading())};
}

msg::RangeBearingObservations toMsg(const runtime::RangeBearingObservationsSample& sample) {
  requireAtMost(sample.observations.size(), wire::kMaxTargets, "range-bearing observations");
  msg::RangeBearingObservations message;
  message.robot(sample.robot.value);
  message.step(sample.step);
  for (const RangeBearingObservation& observation : sample.observations) {
    msg::RangeBearingMeasurement measurement;
    measurement.feature(observation.feature.value);
    measurement.range(observation.measurement(0));
    measurement.bearing(observation.measurement(1));
    message.measurements().push_back(measurement);
  }
  return message;
}

runtime::RangeBearingObservationsSample fromMsg(const msg::RangeBearingObservations& message) {
  requireWithinBound(message.measurements().size(), wire::kMaxTargets,
                     "range-bearing observations");
  runtime::RangeBearingObservationsSample sample;
  sample.robot = RobotId(message.robot());
  sample.step = message.step();
  for (const msg::RangeBearingMeasurement& measurement : message.measurements()) {
    sample.observations.push_back(
        {TargetId(measurement.feature()), {measurement.range(), measurement.bearing()}});
  }
  return sample;
}

msg::UnicycleCommand toMsg(const runtime::UnicycleCommandSample& sample) {
  msg::UnicycleCommand message;
  message.robot(sample.robot.value);
  message.step(sample.step);
  message.velocity(sample.control.velocity);
  message.turn_rate(sample.control.turn_rate);
  return message;
}

runtime::UnicycleCommandSample fromMsg(const msg::UnicycleCommand& message) {
  return {RobotId(message.robot()), message.step(), {message.velocity(), message.turn_rate()}};
}

}  // namespace igmpc::dds
