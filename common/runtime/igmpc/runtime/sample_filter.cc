// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/sample_filter.h"

#include <type_traits>
#include <variant>

namespace igmpc::runtime {

bool topicNamesRobots(Topic topic) {
  switch (topic) {
    case Topic::kStepClock:
    case Topic::kFusedEstimate:
      return false;
    case Topic::kUavPose:
    case Topic::kCameraObservations:
    case Topic::kContribution:
    case Topic::kDetection:
    case Topic::kStepReport:
    case Topic::kPlan:
    case Topic::kCommand:
    case Topic::kHeartbeat:
    case Topic::kPlanarPoseTruth:
    case Topic::kRangeBearingObservations:
    case Topic::kUnicycleCommand:
      return true;
  }
  return false;
}

std::optional<RobotId> robotOf(const Sample& sample) {
  return std::visit(
      [](const auto& value) -> std::optional<RobotId> {
        using SampleType = std::decay_t<decltype(value)>;
        if constexpr (std::is_same_v<SampleType, StepClockSample> ||
                      std::is_same_v<SampleType, FusedEstimateSample>) {
          return std::nullopt;
        } else if constexpr (std::is_same_v<SampleType, ContributionSample>) {
          return value.contribution.robot;
        } else if constexpr (std::is_same_v<SampleType, DetectionSample>) {
          return value.observation.robot;
        } else {
          return value.robot;
        }
      },
      sample);
}

}  // namespace igmpc::runtime
