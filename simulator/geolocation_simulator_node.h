// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/runtime/node_endpoint.h"
#include "igmpc/runtime/node_lifecycle.h"
#include "igmpc/runtime/node_report.h"
#include "igmpc/runtime/peer_table.h"
#include "igmpc/runtime/step_journal.h"
#include "igmpc/runtime/step_mode.h"
#include "igmpc/runtime/transport.h"

namespace igmpc::runtime {

/// Timing of the simulator process.
struct SimulatorNodeOptions {
  runtime::StepMode mode = runtime::StepMode::kLockstep;
  /// Before step 0, wait at most this long for every agent (and the coordinator) [s].
  double startup_timeout_seconds = 60.0;
  /// Before step 0, wait at least this long [s]: time for processes outside the mission (a
  /// monitor, a recorder) to discover the others and match their transient-local topics.
  double start_delay_seconds = 0.0;
  /// Lockstep: every step lasts at least this long [s] (0: as long as its commands take), so a
  /// mission is not over before a process stopped for a few seconds comes back.
  double min_step_seconds = 0.0;
  /// Wait for the coordinator's heartbeat before step 0 (false: agents fly on their fallback).
  bool expect_coordinator = true;
  /// Geolocation: before step 0 also wait (startup_timeout_seconds at most) for a viewer's
  /// heartbeat that says it hears the mission (igmpc-viewer --announce), so it sees every step.
  bool wait_for_viewer = false;
  /// Geolocation: before step 0 also wait for the standby coordinator (igmpc-coordinator
  /// --standby), so it fuses and plans from the first step; at the end, linger for it too.
  bool expect_standby = false;
  /// Lockstep step deadline: advance without the commands still missing after this long [s].
  double command_timeout_seconds = 120.0;
  /// A peer whose last heartbeat is older than this is not live [s].
  double liveliness_timeout_seconds = 10.0;
  double heartbeat_period_seconds = 0.25;
  /// Before the mission starts, rejoin the domain when a needed peer is not heard after this
  /// long [s] (runtime::StartupRejoin); 0: never.
  double rejoin_after_seconds = 15.0;
  /// After the last step, keep the samples available until the peers finished, at most [s].
  double finish_timeout_seconds = 30.0;
  /// Where the simulator persists the rolls it applied, step by step (runtime::StepJournal), so
  /// that a simulator restarted with the same output folder replays the world to where it was and
  /// goes on (docs/reliability.md). Empty: nowhere, and a restart mid-mission is refused.
  std::string journal_path;
  /// The mission's tag (runtime::missionTag), which names the journal's mission.
  std::uint64_t mission_tag = 0;

  /// Empty if valid, else the first bad field and why.
  std::string validate() const;
  /// The process skeleton's options for a simulator (runtime::NodeLifecycle): its waits do not
  /// end on a gone simulator, it being the simulator.
  runtime::NodeLifecycleOptions lifecycle(const std::string& scenario) const;
};

/// What the simulator did, written as simulator.json.
/// What the simulator did, written as simulator.json (completed: all T steps were simulated).
struct SimulatorReport : NodeReport {
  /// (robot, step) pairs advanced without that robot's command: the UAV held its roll.
  int missing_commands = 0;
  int late_commands = 0;      ///< Commands that arrived after their step was simulated.
  int fallback_commands = 0;  ///< Commands the agents chose with their own fallback planner.
  /// Real time: steps at whose tick some live agent's command had not arrived.
  int late_steps = 0;
  std::vector<double> step_wall_seconds;  ///< From publishing step k to publishing step k + 1.
  /// True poses per step 0..T and UAV (scenario order): x, y, altitude, heading, roll.
  std::vector<std::vector<std::vector<double>>> poses;
};

/// The geolocation simulator process (issue 5): owns the ground truth (GeolocationSimulator),
/// publishes the step clock, each UAV's GPS pose and its camera observations, and flies the
/// UAVs with the commands the agents send. In lockstep it advances step k + 1 only when every
/// live agent's command for step k arrived or the step deadline passed; in real time every
/// step_seconds. A missing command holds the UAV's roll.
class GeolocationSimulatorNode {
 public:
  GeolocationSimulatorNode(const GeolocationMissionConfig& config, runtime::Transport& transport,
                           SimulatorNodeOptions options);

  /// Runs the mission to its end or until runtime::stopRequested().
  SimulatorReport run();

 private:
  /// Commands of steps already simulated (simulator_.step()) are late: counted, not used.
  void handle(const runtime::Sample& sample);
  /// The start-up: waits for every agent and (if expected) the coordinator, and the start
  /// delay, then logs who is missing.
  void awaitPeers();
  /// The step to start at: 0, or after a restart into a mission under way the step its journal
  /// replays the world to (with its `observations`). Throws InvalidArgument if it has none.
  int resume(std::vector<CameraObservation>* observations);
  /// The rolls of step `k`: each UAV's command, or its roll held (counted, logged); journaled.
  std::vector<double> rollsOf(int k);
  bool commandsComplete(int step) const;
  bool agentLive(RobotId robot) const;
  void publishStep(const std::vector<CameraObservation>& observations, bool finished);
  /// Replays the steps of the journal (the rolls applied, in order from step 0) and returns the
  /// step reached, with its observations; 0 and none if there is nothing to replay.
  int replayJournal(std::vector<CameraObservation>* observations);

  const GeolocationMissionConfig& config_;
  SimulatorNodeOptions options_;
  GeolocationSimulator simulator_;
  runtime::NodeEndpoint endpoint_;
  runtime::PeerTable peers_;
  runtime::NodeLifecycle lifecycle_;
  std::map<int, std::map<int, runtime::CommandSample>> commands_;  // step -> robot -> command
  std::optional<runtime::StepJournal> journal_;
  SimulatorReport report_;
};

/// Writes `report` as JSON to `path` (atomically). Throws std::runtime_error on I/O failure.
void writeSimulatorReport(const SimulatorReport& report, const std::string& path);

}  // namespace igmpc::runtime
