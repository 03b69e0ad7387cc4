// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "igmpc/viewer/mission_view.h"

namespace igmpc::viewer {

/// What the viewer offers a Foxglove client: one channel per kind of view message, JSON
/// encoded, each with a JSON Schema (docs/viewer.md, "Foxglove").
enum class FoxgloveChannel : std::uint32_t {
  kUavPoses = 1,         ///< /igmpc/uav_poses: uavPosesJson, every step.
  kTargetEstimates = 2,  ///< /igmpc/target_estimates: targetEstimatesJson, every step.
  kNoGoZones = 3,        ///< /igmpc/no_go_zones: noGoZonesJson, every step.
  kObjective = 4,        ///< /igmpc/objective: objectiveJson, every step.
  kPlans = 5,            ///< /igmpc/plans: plansJson, every step a plan is made.
  kHealth = 6,           ///< /igmpc/health: healthJson, once a second.
  /// /igmpc/scene: sceneUpdateJson (foxglove.SceneUpdate, for the 3D panel), every step, and
  /// again when the plans of the newest step arrive.
  kScene = 7,
};

/// One channel as the advertise message describes it.
struct FoxgloveChannelInfo {
  FoxgloveChannel id;
  std::string topic;        ///< For example "/igmpc/uav_poses".
  std::string schema_name;  ///< For example "igmpc.UavPoses".
  std::string schema;       ///< A JSON Schema (draft 2020-12), as text.
};

/// Every channel, in id order.
const std::vector<FoxgloveChannelInfo>& foxgloveChannels();

/// One message on one channel.
struct FoxgloveMessage {
  FoxgloveChannel channel;
  nlohmann::json payload;
};

/// The messages of a step that has just completed (MissionView::takeCompletedSteps): poses,
/// estimates, zones, objective and, with `scene`, the 3D scene of `step` (its entities stamped
/// `timestamp_ns`, nanoseconds since the Unix epoch; the costliest: built only when asked).
std::vector<FoxgloveMessage> stepMessages(const MissionView& view, int step,
                                          std::uint64_t timestamp_ns, bool scene = true);

}  // namespace igmpc::viewer
