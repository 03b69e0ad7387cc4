// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/samples.h"

#include <array>

namespace igmpc::runtime {
namespace {

struct TopicNames {
  std::string_view name;
  std::string_view short_name;
};

constexpr std::array<TopicNames, kTopicCount> kTopicNames{{
    {"igmpc/step_clock", "step_clock"},
    {"igmpc/geolocation/uav_pose", "uav_pose"},
    {"igmpc/geolocation/camera_observations", "camera_observations"},
    {"igmpc/geolocation/contribution", "contribution"},
    {"igmpc/geolocation/detection", "detection"},
    {"igmpc/geolocation/step_report", "step_report"},
    {"igmpc/geolocation/fused_estimate", "fused_estimate"},
    {"igmpc/geolocation/plan", "plan"},
    {"igmpc/geolocation/command", "command"},
    {"igmpc/heartbeat", "heartbeat"},
    {"igmpc/splam/pose_truth", "pose_truth"},
    {"igmpc/splam/range_bearing_observations", "range_bearing_observations"},
    {"igmpc/splam/command", "unicycle_command"},
}};

}  // namespace

std::string_view topicName(Topic topic) { return kTopicNames.at(static_cast<int>(topic)).name; }

std::string_view topicShortName(Topic topic) {
  return kTopicNames.at(static_cast<int>(topic)).short_name;
}

std::string_view roleName(Role role) {
  switch (role) {
    case Role::kSimulator:
      return "simulator";
    case Role::kAgent:
      return "agent";
    case Role::kCoordinator:
      return "coordinator";
    case Role::kViewer:
      return "viewer";
    case Role::kStandbyCoordinator:
      return "standby coordinator";
  }
  return "unknown";
}

std::string_view nodeStateName(NodeState state) {
  switch (state) {
    case NodeState::kStarting:
      return "starting";
    case NodeState::kRunning:
      return "running";
    case NodeState::kFinished:
      return "finished";
    case NodeState::kStopping:
      return "stopping";
  }
  return "unknown";
}

}  // namespace igmpc::runtime
