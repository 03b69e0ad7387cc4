// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <map>
#include <string>
#include <vector>

#include "agents/geolocation_agent_node.h"
#include "igmpc/mission/mission_record.h"
#include "igmpc/mission/splam_mission.h"
#include "igmpc/runtime/node_endpoint.h"
#include "igmpc/runtime/node_lifecycle.h"
#include "igmpc/runtime/peer_table.h"
#include "igmpc/runtime/transport.h"

namespace igmpc::runtime {

/// The SPLAM agent (issue 5): one robot running its own EKF-SLAM and planner, with no
/// coordinator. It receives the range-bearing observations of every step, updates its filter,
/// plans (EETS over its turn-rate options under the dynamic no-go zones, Section 4.1) and sends
/// the first control as its command. It records the mission as runSplamMission does (the true
/// pose comes from the simulator's pose_truth topic, for the record only), so in lockstep its
/// run record equals `igmpc run`'s.
class SplamAgentNode {
 public:
  SplamAgentNode(const SplamMissionConfig& config, runtime::Transport& transport,
                 AgentNodeOptions options);

  AgentReport run();
  /// The run record; complete only if run() reported `completed`.
  const MissionRecord& record() const { return record_; }

 private:
  void handle(const runtime::Sample& sample);
  /// Waits for the observations and the true pose of `step`; false if they never came.
  bool awaitStep(int step);
  void forget(int step);

  const SplamMissionConfig& config_;
  AgentNodeOptions options_;
  runtime::NodeEndpoint endpoint_;
  runtime::PeerTable peers_;
  runtime::NodeLifecycle lifecycle_;
  std::map<int, PlanarPose> truths_;
  std::map<int, std::vector<RangeBearingObservation>> observations_;
  MissionRecord record_;
  AgentReport report_;
};

}  // namespace igmpc::runtime
