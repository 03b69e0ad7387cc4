// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/planning/geolocation_planner.h"
#include "igmpc/runtime/node_endpoint.h"
#include "igmpc/runtime/node_lifecycle.h"
#include "igmpc/runtime/node_report.h"
#include "igmpc/runtime/peer_table.h"
#include "igmpc/runtime/step_mode.h"
#include "igmpc/runtime/transport.h"

namespace igmpc::runtime {

/// Timing and identity of one agent process.
struct AgentNodeOptions {
  RobotId robot;
  runtime::StepMode mode = runtime::StepMode::kLockstep;
  /// Lockstep with a live coordinator: wait this long for the step's plan before falling back [s].
  double plan_timeout_seconds = 100.0;
  /// With no live coordinator: fall back this long after the step's pose arrived [s].
  double absent_coordinator_seconds = 0.5;
  /// The coordinator counts as absent only once the agent has been in the mission this long [s]
  /// (it may still be starting, or still being discovered on a lossy network).
  double startup_grace_seconds = 5.0;
  /// Real time: the plan must arrive within this fraction of the step after the pose.
  double real_time_plan_fraction = 0.7;
  /// Give up when the simulator has not been heard of for this long [s].
  double simulator_timeout_seconds = 60.0;
  double liveliness_timeout_seconds = 10.0;
  double heartbeat_period_seconds = 0.25;
  /// Before the mission starts, rejoin the domain when a needed peer is not heard after this
  /// long [s] (runtime::StartupRejoin); 0: never.
  double rejoin_after_seconds = 15.0;

  std::string validate() const;
  /// The process skeleton's options for this agent (runtime::NodeLifecycle).
  runtime::NodeLifecycleOptions lifecycle(const std::string& scenario,
                                          runtime::WaitRules waits = {}) const;
};

/// One step of an agent, as its report lists it.
struct AgentStepRecord {
  int step = 0;
  double roll = 0.0;      ///< Commanded roll [rad] (SPLAM: the commanded turn rate [rad/s]).
  bool fallback = false;  ///< Chosen by the agent's own greedy plan.
  /// The command satisfies every hard constraint of the agent's belief (working area, no-go
  /// zones, bank and roll-rate limits) for the step.
  bool feasible = true;
  bool fused_estimate = true;  ///< Contributions were linearised at the coordinator's estimate.
  int contributions = 0;
  int detections = 0;
  /// Sent after the simulator had moved on (the agent was behind): no command for the step.
  bool late = false;
  /// The plan flown was the standby coordinator's (followedCoordinator).
  bool standby_plan = false;
};

/// What an agent did, written as agent-<id>.json.
struct AgentReport : NodeReport {
  RobotId robot;
  int fallback_steps = 0;
  int infeasible_fallbacks = 0;  ///< Fallback commands that violate a constraint (none found).
  int late_plans = 0;            ///< Plans that arrived after the agent had fallen back.
  int standby_plans = 0;         ///< Steps flown on the standby coordinator's plan.
  int joined_at_step = 0;        ///< The simulator's step when this process started (0: fresh).
  int rejoins = 0;               ///< Times it found itself behind the simulator and caught up.
  int skipped_steps = 0;         ///< Steps simulated while it was behind (nothing sent for them).
  std::vector<AgentStepRecord> steps;
};

/// The agent of one UAV (issue 5): receives its pose and camera observations, computes its
/// contributions (eqs. 16-17) at the latest fused estimate and publishes them with its sequence
/// numbers, then forwards the first roll of its plan as its command. If no plan arrives by the
/// step deadline it falls back to its own greedy plan on its last known belief (a
/// GeolocationPlanner with this UAV alone), within every constraint, and logs it. Without a
/// coordinator it also fuses its own contributions, so its belief and no-go zones still evolve.
class GeolocationAgentNode {
 public:
  GeolocationAgentNode(const GeolocationMissionConfig& config, runtime::Transport& transport,
                       AgentNodeOptions options);

  AgentReport run();

 private:
  void handle(const runtime::Sample& sample);
  /// The start-up: waits for the simulator's clock, the peers and the claim window, and throws
  /// InvalidArgument if another live agent flies this robot.
  void join();
  /// Waits for the pose (and observations) of step `*k`; catches up first when the simulator is
  /// past it, moving `*k` on. False at a stop request or once the simulator is gone.
  bool awaitStepData(int* k);
  /// Waits for the plan of step `k` of the coordinator it follows (followedCoordinator, looked
  /// at again while it waits): none at its deadline, at a stop request or when the simulator
  /// moved past `k` meanwhile.
  std::optional<runtime::PlanSample> awaitPlan(int k);
  /// The plan of step `k` of the coordinator followed now, if it arrived (with none followed:
  /// the primary's, else the standby's).
  std::optional<runtime::PlanSample> followedPlan(int k) const;
  /// Sends the command of step `k` (the plan's first roll, else the fallback's) and forgets
  /// what no later step needs.
  void command(int k, const std::optional<runtime::PlanSample>& plan, AgentStepRecord* record);
  /// The primary or the standby coordinator is live.
  bool coordinatorLive() const;
  Clock::time_point planDeadline(Clock::time_point pose_arrival) const;
  void publishContributions(int step);
  /// Publishes the contributions and detections of `step` (linearised at local_belief_), counts
  /// them in `record`, then updates local_belief_ with them.
  void publishObservationsOf(int step, AgentStepRecord* record);
  double fallbackRoll(int step, AgentStepRecord* record);
  /// Behind the simulator at step `k` (this process was hung or cut off): sends what its camera
  /// saw in the steps it missed (those still held) and returns the simulator's current step.
  int catchUp(int k);
  /// True when the pose (and, after step 0, the observations) of step `k` are here.
  bool haveStepData(int k) const;

  const GeolocationMissionConfig& config_;
  AgentNodeOptions options_;
  std::size_t index_ = 0;  // of the UAV in the scenario
  GeolocationPlannerConfig planner_config_;
  GeolocationPlanner fallback_planner_;
  std::mt19937_64 random_;
  runtime::NodeEndpoint endpoint_;
  runtime::PeerTable peers_;
  runtime::NodeLifecycle lifecycle_;
  Clock::time_point joined_;  // when it heard the simulator's clock

  std::map<int, UavPose> poses_;
  std::map<int, Clock::time_point> pose_arrivals_;
  std::map<int, std::vector<CameraObservation>> observations_;
  std::map<int, GeolocationBelief> fused_;
  std::map<int, runtime::PlanSample> plans_[2];  // per CoordinatorSlot: step -> plan
  int finished_plans_before_ = 0;                // plans for steps already commanded arrive late
  std::set<int> fell_back_at_;  // recent steps flown on the fallback (late plans' steps)
  /// The agent's own belief after the latest step it processed: the fused estimate it used plus
  /// its own contributions of the step.
  GeolocationBelief local_belief_;
  int clock_step_ = -1;  // the simulator's latest step (-1: not heard yet)
  bool catching_up_ = false;
  int latest_plan_step_ = -1;  // the newest step a plan of the coordinator arrived for  // joined
                               // late or found behind: the next step must not wait long
  AgentReport report_;
};

void writeAgentReport(const AgentReport& report, const std::string& path);

}  // namespace igmpc::runtime
