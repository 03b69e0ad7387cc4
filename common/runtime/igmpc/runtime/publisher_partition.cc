// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/publisher_partition.h"

#include <string_view>
#include <type_traits>
#include <variant>

#include "igmpc/core/error.h"

namespace igmpc::runtime {
namespace {

// Who writes a topic.
enum class Writer { kSimulator, kCoordinator, kAgent, kAnyone };

Writer writerOf(Topic topic) {
  switch (topic) {
    case Topic::kStepClock:
    case Topic::kUavPose:
    case Topic::kCameraObservations:
    case Topic::kPlanarPoseTruth:
    case Topic::kRangeBearingObservations:
      return Writer::kSimulator;
    case Topic::kFusedEstimate:
    case Topic::kPlan:
      return Writer::kCoordinator;
    case Topic::kContribution:
    case Topic::kDetection:
    case Topic::kStepReport:
    case Topic::kCommand:
    case Topic::kUnicycleCommand:
      return Writer::kAgent;
    case Topic::kHeartbeat:
      return Writer::kAnyone;
  }
  return Writer::kAnyone;
}

}  // namespace

std::string robotPartition(RobotId robot) { return "robot-" + std::to_string(robot.value); }

std::string identityPartition(const std::string& identity) {
  if (identity == kSimulatorPartition || identity == kCoordinatorPartition) return identity;
  constexpr std::string_view kAgentPrefix = "agent-";
  if (identity.size() > kAgentPrefix.size() && identity.starts_with(kAgentPrefix) &&
      identity.find_first_not_of("0123456789", kAgentPrefix.size()) == std::string::npos) {
    return "robot-" + identity.substr(kAgentPrefix.size());
  }
  throw InvalidArgument("security identity: expected simulator, coordinator or agent-<id>, got '" +
                        identity + "'");
}

std::string publisherPartition(const Sample& sample) {
  return std::visit(
      [](const auto& value) -> std::string {
        using SampleType = std::decay_t<decltype(value)>;
        if constexpr (std::is_same_v<SampleType, ContributionSample>) {
          return robotPartition(value.contribution.robot);
        } else if constexpr (std::is_same_v<SampleType, DetectionSample>) {
          return robotPartition(value.observation.robot);
        } else if constexpr (std::is_same_v<SampleType, StepReportSample> ||
                             std::is_same_v<SampleType, CommandSample> ||
                             std::is_same_v<SampleType, UnicycleCommandSample>) {
          return robotPartition(value.robot);
        } else if constexpr (std::is_same_v<SampleType, HeartbeatSample>) {
          switch (value.role) {
            case Role::kSimulator:
              return kSimulatorPartition;
            case Role::kCoordinator:
            case Role::kStandbyCoordinator:  // with the coordinator's identity and permissions
              return kCoordinatorPartition;
            case Role::kViewer:  // not with DDS-Security (docs/viewer.md): no process reads it
              return "viewer";
            case Role::kAgent:
              break;
          }
          // An agent without a robot names no partition any process writes in.
          return value.robot ? robotPartition(*value.robot) : std::string("robot-none");
        } else if constexpr (std::is_same_v<SampleType, FusedEstimateSample> ||
                             std::is_same_v<SampleType, PlanSample>) {
          return kCoordinatorPartition;
        } else {
          return kSimulatorPartition;
        }
      },
      sample);
}

std::vector<std::string> writerPartitions(Topic topic, const std::vector<RobotId>& robots) {
  std::vector<std::string> partitions;
  const Writer writer = writerOf(topic);
  if (writer == Writer::kSimulator || writer == Writer::kAnyone) {
    partitions.emplace_back(kSimulatorPartition);
  }
  if (writer == Writer::kCoordinator || writer == Writer::kAnyone) {
    partitions.emplace_back(kCoordinatorPartition);
  }
  if (writer == Writer::kAgent || writer == Writer::kAnyone) {
    for (const RobotId robot : robots) partitions.push_back(robotPartition(robot));
  }
  return partitions;
}

}  // namespace igmpc::runtime
