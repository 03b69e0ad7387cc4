// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/sample_validator.h"

#include <cmath>
#include <string>

#include "igmpc/logging.h"
#include "igmpc/runtime/contribution_ledger.h"

namespace igmpc::runtime {
namespace {

template <typename Derived>
bool allFinite(const Eigen::MatrixBase<Derived>& numbers) {
  return numbers.allFinite();
}

void requireFinite(bool finite, const char* what) {
  if (!finite) {
    throw InvalidSample(DropReason::kNonFinite,
                        std::string(what) + ": expected finite numbers, got NaN or infinity");
  }
}

bool finitePose(const UavPose& pose) {
  return std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.altitude) &&
         std::isfinite(pose.heading) && std::isfinite(pose.roll);
}

}  // namespace

SampleValidator::SampleValidator(MissionIds ids) : steps_(ids.steps) {
  for (RobotId robot : ids.robots) robots_.insert(robot);
  for (TargetId target : ids.targets) targets_.insert(target);
}

void SampleValidator::setOldestStep(Topic topic, int step) {
  oldest_step_[static_cast<int>(topic)] = step;
}

void SampleValidator::checkStep(Topic topic, int step, const char* what) const {
  const int oldest = oldest_step_[static_cast<int>(topic)];
  if (step < oldest || step > steps_) {
    throw InvalidSample(DropReason::kStaleStep,
                        std::string(what) + ": expected a step in [" + std::to_string(oldest) +
                            ", " + std::to_string(steps_) + "], got " + std::to_string(step));
  }
}

void SampleValidator::checkRobot(RobotId robot, const char* what) const {
  if (!knownRobot(robot)) {
    throw InvalidSample(DropReason::kUnknownId,
                        std::string(what) + ": unknown robot id " + std::to_string(robot.value));
  }
}

void SampleValidator::checkTarget(TargetId target, const char* what) const {
  if (!knownTarget(target)) {
    throw InvalidSample(DropReason::kUnknownId,
                        std::string(what) + ": unknown target id " + std::to_string(target.value));
  }
}

void SampleValidator::checkSequenceNumber(std::int64_t number, int step, const char* what) {
  if (stepOfSequenceNumber(number) != step) {
    throw InvalidSample(DropReason::kInconsistent,
                        std::string(what) + ": sequence number " + std::to_string(number) +
                            " is not one of step " + std::to_string(step));
  }
}

std::optional<InvalidSample> SampleValidator::check(const Sample& sample) const {
  const Topic topic = topicOf(sample);
  try {
    if (const auto* clock = std::get_if<StepClockSample>(&sample)) {
      if (clock->steps != steps_) {
        throw InvalidSample(DropReason::kInconsistent, "step clock: expected a mission of " +
                                                           std::to_string(steps_) + " steps, got " +
                                                           std::to_string(clock->steps));
      }
      checkStep(topic, clock->step, "step clock");
    } else if (const auto* pose = std::get_if<UavPoseSample>(&sample)) {
      checkRobot(pose->robot, "uav pose");
      requireFinite(finitePose(pose->pose), "uav pose");
      checkStep(topic, pose->step, "uav pose");
    } else if (const auto* camera = std::get_if<CameraObservationsSample>(&sample)) {
      checkRobot(camera->robot, "camera observations");
      checkStep(topic, camera->step, "camera observations");
      if (camera->observations.size() > targets_.size()) {
        throw InvalidSample(DropReason::kWrongSize,
                            "camera observations: expected at most " +
                                std::to_string(targets_.size()) + " (one per target), got " +
                                std::to_string(camera->observations.size()));
      }
      std::set<TargetId> seen;
      for (const CameraObservation& observation : camera->observations) {
        checkTarget(observation.target, "camera observation");
        requireFinite(allFinite(observation.measurement), "camera observation");
        if (!seen.insert(observation.target).second) {
          throw InvalidSample(DropReason::kInconsistent,
                              "camera observations: target " +
                                  std::to_string(observation.target.value) + " measured twice");
        }
      }
    } else if (const auto* contribution = std::get_if<ContributionSample>(&sample)) {
      const InformationContribution& value = contribution->contribution;
      checkRobot(value.robot, "contribution");
      checkTarget(value.target, "contribution");
      requireFinite(allFinite(value.information) && allFinite(value.information_vector),
                    "contribution");
      if (contribution->sequence_number < 0) {
        throw InvalidSample(DropReason::kInconsistent, "contribution: negative sequence number");
      }
      const double scale = value.information.cwiseAbs().maxCoeff();
      if (!(value.information - value.information.transpose()).isZero(1e-9 * scale + 1e-300) ||
          (value.information.diagonal().array() < 0.0).any()) {
        throw InvalidSample(DropReason::kInconsistent,
                            "contribution: information must be symmetric positive semidefinite");
      }
      checkStep(topic, value.step, "contribution");
      checkSequenceNumber(contribution->sequence_number, value.step, "contribution");
    } else if (const auto* detection = std::get_if<DetectionSample>(&sample)) {
      checkRobot(detection->observation.robot, "detection");
      checkTarget(detection->observation.target, "detection");
      requireFinite(allFinite(detection->observation.measurement), "detection");
      requireFinite(finitePose(detection->pose), "detection pose");
      if (detection->sequence_number < 0) {
        throw InvalidSample(DropReason::kInconsistent, "detection: negative sequence number");
      }
      checkStep(topic, detection->observation.step, "detection");
      checkSequenceNumber(detection->sequence_number, detection->observation.step, "detection");
    } else if (const auto* report = std::get_if<StepReportSample>(&sample)) {
      checkRobot(report->robot, "step report");
      checkStep(topic, report->step, "step report");
      // Compared, never subtracted: arbitrary numbers off the wire must not overflow.
      const std::int64_t first = firstSequenceNumber(report->step);  // the step is in 0..T
      const std::int64_t end = report->end_sequence_number;
      if (report->first_sequence_number != first || end < first ||
          end > first + static_cast<std::int64_t>(targets_.size())) {
        throw InvalidSample(DropReason::kInconsistent,
                            "step report: expected first = step * " +
                                std::to_string(kSequenceNumbersPerStep) +
                                " <= end <= first + targets, got [" +
                                std::to_string(report->first_sequence_number) + ", " +
                                std::to_string(report->end_sequence_number) + ")");
      }
    } else if (const auto* fused = std::get_if<FusedEstimateSample>(&sample)) {
      checkStep(topic, fused->step, "fused estimate");
      for (const TargetBelief& target : fused->belief.targets()) {
        checkTarget(target.id, "fused estimate");
        requireFinite(allFinite(target.estimate) && allFinite(target.information),
                      "fused estimate");
      }
    } else if (const auto* plan = std::get_if<PlanSample>(&sample)) {
      checkRobot(plan->robot, "plan");
      for (double roll : plan->rolls) requireFinite(std::isfinite(roll), "plan");
      checkStep(topic, plan->step, "plan");
    } else if (const auto* command = std::get_if<CommandSample>(&sample)) {
      checkRobot(command->robot, "command");
      requireFinite(std::isfinite(command->roll), "command");
      checkStep(topic, command->step, "command");
    } else if (const auto* heartbeat = std::get_if<HeartbeatSample>(&sample)) {
      if (heartbeat->role == Role::kAgent) {
        if (!heartbeat->robot) {
          throw InvalidSample(DropReason::kUnknownId, "heartbeat: an agent without a robot id");
        }
        checkRobot(*heartbeat->robot, "heartbeat");
      }
    } else if (const auto* truth = std::get_if<PlanarPoseTruthSample>(&sample)) {
      checkRobot(truth->robot, "pose truth");
      checkStep(topic, truth->step, "pose truth");
      requireFinite(allFinite(truth->pose), "pose truth");
    } else if (const auto* ranges = std::get_if<RangeBearingObservationsSample>(&sample)) {
      checkRobot(ranges->robot, "range-bearing observations");
      checkStep(topic, ranges->step, "range-bearing observations");
      if (ranges->observations.size() > targets_.size()) {
        throw InvalidSample(DropReason::kWrongSize,
                            "range-bearing observations: more than one per feature");
      }
      for (const RangeBearingObservation& observation : ranges->observations) {
        checkTarget(observation.feature, "range-bearing observation");
        requireFinite(allFinite(observation.measurement), "range-bearing observation");
      }
    } else if (const auto* unicycle = std::get_if<UnicycleCommandSample>(&sample)) {
      checkRobot(unicycle->robot, "unicycle command");
      checkStep(topic, unicycle->step, "unicycle command");
      requireFinite(
          std::isfinite(unicycle->control.velocity) && std::isfinite(unicycle->control.turn_rate),
          "unicycle command");
    }
  } catch (const InvalidSample& invalid) {
    return invalid;
  }
  return std::nullopt;
}

bool SampleValidator::accept(const Sample& sample, DropCounters& drops) const {
  const std::optional<InvalidSample> invalid = check(sample);
  if (!invalid) return true;
  drops.record(topicOf(sample), invalid->reason());
  log()->warn("dropped a {} sample ({}): {}", topicShortName(topicOf(sample)),
              dropReasonName(invalid->reason()), invalid->what());
  return false;
}

}  // namespace igmpc::runtime
