// SPDX-License-Identifier: Apache-2.0
#include "igmpc/viewer/viewer_announcement.h"

#include <algorithm>
#include <utility>
#include <vector>

#include "igmpc/logging.h"

namespace igmpc::viewer {
namespace {

bool heard(const MissionView& view, runtime::Role role, std::optional<RobotId> robot) {
  return std::any_of(
      view.processes().begin(), view.processes().end(),
      [&](const ProcessHealth& process) { return process.role == role && process.robot == robot; });
}

}  // namespace

std::string notYetHeard(const MissionView& view, const runtime::Transport& transport) {
  const MissionLayout& layout = view.layout();
  std::vector<std::string> missing;
  if (!heard(view, runtime::Role::kSimulator, std::nullopt)) missing.emplace_back("simulator");
  if (!heard(view, runtime::Role::kCoordinator, std::nullopt)) missing.emplace_back("coordinator");
  for (RobotId robot : layout.uavs) {
    if (!heard(view, runtime::Role::kAgent, robot)) {
      missing.push_back("agent-" + std::to_string(robot.value));
    }
  }
  const int agents = static_cast<int>(layout.uavs.size());
  const std::pair<runtime::Topic, int> writers[] = {
      {runtime::Topic::kStepClock, 1},     {runtime::Topic::kUavPose, 1},
      {runtime::Topic::kFusedEstimate, 1}, {runtime::Topic::kPlan, 1},
      {runtime::Topic::kCommand, agents},
  };
  for (const auto& [topic, expected] : writers) {
    const std::optional<int> matched = transport.matchedWriters(topic);
    if (matched && *matched < expected) {
      missing.push_back(std::string(runtime::topicName(topic)) + " (" + std::to_string(*matched) +
                        " of " + std::to_string(expected) + " writers)");
    }
  }
  std::string joined;
  for (const std::string& part : missing) joined += (joined.empty() ? "" : ", ") + part;
  return joined;
}

ViewerAnnouncement::ViewerAnnouncement(runtime::Transport& transport, const std::string& scenario,
                                       double heartbeat_period_seconds)
    : transport_(transport),
      heartbeat_(transport,
                 runtime::HeartbeatSample{.role = runtime::Role::kViewer,
                                          .robot = std::nullopt,
                                          .step = 0,
                                          .state = runtime::NodeState::kStarting,
                                          .scenario = scenario},
                 heartbeat_period_seconds),
      last_log_(Clock::now()) {}

bool ViewerAnnouncement::update(const MissionView& view) {
  if (connected_) return true;
  const std::string missing = notYetHeard(view, transport_);
  if (missing.empty()) {
    connected_ = true;
    heartbeat_.markConnected();
    log()->info("viewer: hears every process of the mission and every writer it reads");
  } else if (Clock::now() - last_log_ >= std::chrono::seconds(5)) {
    last_log_ = Clock::now();
    log()->info("viewer: does not hear yet: {}", missing);
  }
  return connected_;
}

}  // namespace igmpc::viewer
