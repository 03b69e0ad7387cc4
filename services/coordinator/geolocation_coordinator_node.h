// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "igmpc/mission/geolocation_fusion_centre.h"
#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/mission/mission_record.h"
#include "igmpc/planning/geolocation_planner.h"
#include "igmpc/planning/plan_refiner.h"
#include "igmpc/runtime/contribution_ledger.h"
#include "igmpc/runtime/node_endpoint.h"
#include "igmpc/runtime/node_lifecycle.h"
#include "igmpc/runtime/node_report.h"
#include "igmpc/runtime/peer_table.h"
#include "igmpc/runtime/step_mode.h"
#include "igmpc/runtime/transport.h"
#include "services/coordinator/coordinator_journal.h"

namespace igmpc::runtime {

/// Timing of the coordinator process.
struct CoordinatorNodeOptions {
  runtime::StepMode mode = runtime::StepMode::kLockstep;
  /// Lockstep: fuse a step without the contributions still missing after this long [s].
  double contribution_timeout_seconds = 120.0;
  /// Real time: fuse this fraction of a step after the step's poses arrived, with what came.
  double real_time_fusion_fraction = 0.25;
  /// Real time: the planning budget, as a fraction of a step (the scenario's deadline may be
  /// shorter).
  double real_time_plan_fraction = 0.4;
  /// Agents not heard of this long after the simulator's clock was first heard are not waited
  /// for [s].
  double startup_grace_seconds = 5.0;
  /// Give up when the simulator has not been heard of for this long [s].
  double simulator_timeout_seconds = 60.0;
  double liveliness_timeout_seconds = 10.0;
  double heartbeat_period_seconds = 0.25;
  /// Before the mission starts, rejoin the domain when a needed peer is not heard after this
  /// long [s] (runtime::StartupRejoin); 0: never.
  double rejoin_after_seconds = 15.0;
  /// Where the record is persisted step by step (CoordinatorJournal); empty: nowhere, and a
  /// restarted coordinator recovers only what the durable topics still hold.
  std::string journal_path;
  /// The mission's tag (runtime::missionTag), which names the journal's mission.
  std::uint64_t mission_tag = 0;
  /// Run as the hot standby (role kStandbyCoordinator): fuse and plan every step as the primary
  /// does, and publish plans and fused estimates marked standby, which agents follow when the
  /// primary is dead or hung (followedCoordinator). Its record is the mission's if the primary's
  /// is not complete.
  bool standby = false;

  std::string validate() const;
};

/// An agent the coordinator stopped hearing from, or heard from again.
struct PeerEvent {
  RobotId robot;
  std::string kind;  ///< "lost", "never_seen" or "rejoined".
  int step = 0;      ///< The simulator's step when it was noticed.
  double unix_seconds = 0.0;
  /// Time since its last heartbeat when noticed [s] (-1: never heard).
  double silent_seconds = -1.0;
};

/// What the coordinator did besides the run record, written as coordinator.json.
/// What the coordinator did, written as coordinator.json; steps_done counts the steps fused
/// (written as `steps_fused` too).
struct CoordinatorReport : NodeReport {
  /// Steps fused without every robot's full contributions (deadline passed or agent absent).
  int incomplete_fusions = 0;
  /// Real time: plans that took longer than the planning budget.
  int late_plans = 0;
  /// Steps at which some UAV did not fly the first roll of the coordinator's plan (its agent
  /// flew its own fallback, or the simulator held the roll of a command it did not get in time).
  /// A fallback that chose the plan's roll anyway is not counted.
  int off_plan_steps = 0;
  std::int64_t contributions_fused = 0;
  std::int64_t detections_fused = 0;
  std::int64_t duplicates = 0;  ///< Contributions or detections already fused: ignored.
  std::int64_t gaps = 0;        ///< Sequence numbers found missing.
  /// (robot, step) pairs fused without the robot's step report (agent absent or lost).
  std::int64_t missing_reports = 0;
  /// Contributions and detections that arrived after their step was fused, fused with the next.
  std::int64_t late_samples = 0;
  struct Fused {
    std::int64_t contributions = 0;
    std::int64_t detections = 0;
  };
  std::map<int, Fused> fused_by_robot;  ///< robot -> what was fused of it
  /// The step it started at: > 0 after a restart, when it rebuilt the belief from the agents'
  /// durable contributions (in rebuild_seconds).
  int rebuilt_at_step = 0;
  double rebuild_seconds = 0.0;
  int agent_losses = 0;
  int agent_rejoins = 0;
  std::vector<PeerEvent> peer_events;
  std::vector<double> planning_wall_seconds;  ///< Per step: planning only.
  /// Per step k >= 1: from the plan of step k - 1 published to the fused estimate of step k
  /// published (the time the distributed loop takes around the plan).
  std::vector<double> loop_wall_seconds;
};

/// The fusion centre and central planner (issue 5): fuses each contribution exactly once
/// (dedupe by robot and sequence number, gaps logged) with fuseStep, publishes the fused
/// estimates, plans with GeolocationPlanner (EETS, refined if a refiner is given) and publishes
/// each robot's plan. It records the mission with GeolocationRecorder, so its run record is the
/// one `igmpc run` writes: in lockstep, the same numbers.
class GeolocationCoordinatorNode {
 public:
  GeolocationCoordinatorNode(const GeolocationMissionConfig& config, runtime::Transport& transport,
                             CoordinatorNodeOptions options, GeolocationRefiner* refiner = nullptr);

  /// Runs the mission to its end or until runtime::stopRequested().
  CoordinatorReport run();

  /// The run record: complete if run() reported `completed`, marked interrupted if `stopped`;
  /// none otherwise, and none if the mission never started here (no poses of its first step
  /// came), so that no record of zero steps stands for a mission that was never flown.
  const std::optional<MissionRecord>& record() const { return record_; }

 private:
  void handle(const runtime::Sample& sample);
  /// The start-up: waits for the simulator's clock and the poses of its step (the handshake
  /// marks the coordinator connected once it hears the simulator and every agent), then opens
  /// the journal and, after a restart, rebuilds the belief. The first step, or none if the
  /// simulator went or a stop came first.
  std::optional<int> join(GeolocationFusionCentre& centre);
  /// Step `k`: plans from `*poses` and publishes the plans, waits for step k + 1's poses and
  /// contributions, fuses and records it and publishes the fused estimate; `*poses` become
  /// those of k + 1. False if the mission ends (stop request, simulator gone) before the fusion.
  bool planAndFuse(int k, std::vector<UavPose>* poses, GeolocationFusionCentre& centre);
  bool agentAbsent(RobotId robot) const;
  bool stepObserved(int step) const;
  bool contributionsComplete(int step) const;
  /// The step a received contribution of `step` is fused with: its own, or the next one to fuse.
  int pendingStep(int step);
  /// Logs and records every agent that went absent or came back since the last call.
  void notePeerChanges(int step);
  /// What arrived for `step` (contributions and detections), for the fusion; counts what is
  /// missing, and forgets the step's samples.
  TeamStepOutput received(int step, const GeolocationPlannerConfig& planner);
  /// After a restart at `step`: waits for the agents' durable history and fuses steps 1..step
  /// in order, as the coordinator before did, recording steps 0..step as it goes (from the
  /// journal, else from the poses and observations the durable topics still hold).
  void rebuild(int step, GeolocationFusionCentre& centre);
  /// The poses of `step` received (durable history included), if every UAV's arrived.
  std::optional<std::vector<UavPose>> receivedPoses(int step) const;
  /// The camera observations of `step` received, if every UAV's arrived.
  std::optional<std::vector<CameraObservation>> receivedObservations(int step) const;
  /// Advances `centre` by the step `record` with `team`, and journals a planned step.
  void advance(GeolocationFusionCentre& centre, const GeolocationStepRecord& record,
               const TeamStepOutput& team);
  void publishPlans(int step, const GeolocationPlanningResult& result,
                    const std::vector<double>& first_controls);

  const GeolocationMissionConfig& config_;
  CoordinatorNodeOptions options_;
  GeolocationRefiner* refiner_;
  runtime::NodeEndpoint endpoint_;
  runtime::PeerTable peers_;
  runtime::NodeLifecycle lifecycle_;
  runtime::ContributionLedger ledger_;
  runtime::DropCounters duplicates_;
  Clock::time_point joined_;  // when the simulator's clock was first heard

  std::map<int, std::map<int, UavPose>> poses_;                                // step -> robot
  std::map<int, std::map<int, std::vector<CameraObservation>>> observations_;  // step -> robot
  std::map<int, std::vector<InformationContribution>> contributions_;          // step
  std::map<int, std::vector<runtime::DetectionSample>> detections_;            // step
  std::map<int, bool> absent_;  // robot -> absent when last looked
  int clock_step_ = -1;         // the simulator's latest step (-1: not heard yet)
  std::optional<MissionRecord> record_;
  CoordinatorReport report_;
  std::optional<CoordinatorJournal> journal_;
};

void writeCoordinatorReport(const CoordinatorReport& report, const std::string& path);

}  // namespace igmpc::runtime
