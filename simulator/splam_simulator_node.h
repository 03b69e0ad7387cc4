// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <map>
#include <string>

#include "igmpc/mission/splam_mission.h"
#include "igmpc/runtime/node_endpoint.h"
#include "igmpc/runtime/node_lifecycle.h"
#include "igmpc/runtime/peer_table.h"
#include "igmpc/runtime/transport.h"
#include "simulator/geolocation_simulator_node.h"

namespace igmpc::runtime {

/// The SPLAM simulator process: owns the robot's true pose and the features (SplamSimulator),
/// publishes the step clock, the range-bearing observations of every step (from step 0, as
/// runSplamMission observes before its first plan) and the true pose (for the run record only),
/// and moves the robot with the agent's unicycle commands. Lockstep and real time as the
/// geolocation simulator; a missing command repeats the robot's previous control.
class SplamSimulatorNode {
 public:
  SplamSimulatorNode(const SplamMissionConfig& config, runtime::Transport& transport,
                     SimulatorNodeOptions options);

  SimulatorReport run();

 private:
  void handle(const runtime::Sample& sample);
  /// The start-up: waits for the agent (and the start delay); refuses to start into a mission
  /// under way (InvalidArgument).
  void awaitAgent();
  /// The control of step `k`: the agent's command, or `previous` repeated (counted, logged).
  UnicycleControl controlOf(int k, const UnicycleControl& previous);
  bool agentLive() const;
  void publishStep(bool finished);

  const SplamMissionConfig& config_;
  SimulatorNodeOptions options_;
  SplamSimulator simulator_;
  runtime::NodeEndpoint endpoint_;
  runtime::PeerTable peers_;
  runtime::NodeLifecycle lifecycle_;
  std::map<int, UnicycleControl> commands_;  // step -> control
  SimulatorReport report_;
};

}  // namespace igmpc::runtime
