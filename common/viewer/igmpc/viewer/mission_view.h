// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "igmpc/constraints/no_go_zone.h"
#include "igmpc/core/ids.h"
#include "igmpc/models/uav_model.h"
#include "igmpc/runtime/drop_counters.h"
#include "igmpc/runtime/samples.h"

namespace igmpc::viewer {

/// What does not change during a mission: its name, length and team, and the working area.
struct MissionLayout {
  std::string scenario;       ///< The scenario's name.
  int steps = 0;              ///< T.
  double step_seconds = 0.0;  ///< [s].
  WorkingArea area;           ///< The box the UAVs must stay inside [m].
  std::vector<RobotId> uavs;  ///< In scenario order.
  std::vector<TargetId> targets;
};

/// One target as the view shows it at a step.
struct TargetView {
  TargetId id;
  Eigen::Vector3d estimate = Eigen::Vector3d::Zero();  ///< World ENU [m].
  /// P = I^-1 [m^2]; none where the view does not know it (a replay's steps before the last).
  std::optional<Eigen::Matrix3d> covariance;
};

/// The fused belief after the update of one step, and what follows from it.
struct EstimateAtStep {
  int step = 0;
  std::vector<TargetView> targets;  ///< Sorted by id.
  std::vector<NoGoZone> zones;      ///< The paper's no-go zones of that belief.
  std::string objective_name;       ///< For example "min_eig(information)".
  double objective_value = 0.0;     ///< As run.json records it for that step.
};

/// One UAV's part of the joint plan made at `step`.
struct PlanView {
  RobotId robot;
  int step = 0;
  std::vector<double> rolls;  ///< [rad], for steps step, step + 1, ...
  /// Where flying the rolls from the pose of `step` leads (x, y) [m], a few points per step.
  std::vector<Eigen::Vector2d> path;
};

/// One process as its heartbeats describe it.
struct ProcessHealth {
  runtime::Role role = runtime::Role::kAgent;
  std::optional<RobotId> robot;
  runtime::NodeState state = runtime::NodeState::kStarting;
  int step = 0;
  bool connected = false;
  double last_heard_seconds = 0.0;  ///< On the caller's clock [s].
  std::int64_t heartbeats = 0;
};

/// What the simulator's step clock last said.
struct StepClockView {
  int step = -1;  ///< -1: not heard yet.
  bool finished = false;
  bool real_time = false;
};

/// The state of one geolocation mission as a read-only observer sees it, built from updates
/// (live: LiveViewFeed from runtime samples; replay: RunReplay from run.json). Not
/// thread-safe: one thread updates and reads it. Every update changes version().
class MissionView {
 public:
  explicit MissionView(MissionLayout layout);

  /// The GPS pose of `robot` at `step`. Unknown robots are ignored (the layout names the team).
  void setPose(RobotId robot, int step, const UavPose& pose);
  /// The belief after the update of `estimate.step` (a later one replaces an earlier one of
  /// the same step).
  void setEstimate(EstimateAtStep estimate);
  /// A UAV's newest plan (an older plan than the one held is ignored).
  void setPlan(PlanView plan);
  /// An agent's command for `step`; `fallback`: the agent flew its own greedy roll, having no
  /// plan of that step by its deadline (CommandSample::fallback).
  void noteCommand(RobotId robot, int step, bool fallback);
  /// A heartbeat heard at `now_seconds`.
  void noteHeartbeat(const runtime::HeartbeatSample& heartbeat, double now_seconds);
  void noteStepClock(const runtime::StepClockSample& clock);
  /// The viewer's own drop counts (its Transport's: samples of another mission, malformed
  /// ones). Changes version() only if a count changed.
  void noteViewerDrops(const runtime::DropCounters& drops);

  /// The steps that became complete (every UAV's pose and the estimate known) since the last
  /// call, in increasing order: each step is returned once.
  std::vector<int> takeCompletedSteps();
  /// The steps whose plans of every UAV became known since the last call, each once.
  std::vector<int> takeCompletedPlanSteps();

  const MissionLayout& layout() const { return layout_; }
  /// Each UAV's poses by step.
  const std::map<int, UavPose>& poses(RobotId robot) const;
  /// The pose of `robot` at `step`, if known.
  std::optional<UavPose> pose(RobotId robot, int step) const;
  /// The estimate of `step`, if known.
  const EstimateAtStep* estimate(int step) const;
  /// The newest estimate, if any.
  const EstimateAtStep* latestEstimate() const;
  /// Objective values by step.
  std::map<int, std::pair<std::string, double>> objectiveSeries() const;
  /// Each UAV's newest plan.
  const std::map<RobotId, PlanView>& plans() const { return plans_; }
  /// The plans of every UAV made at `step`, when all are known (else empty).
  std::vector<PlanView> plansOfStep(int step) const;
  /// The newest plan of `robot` made at `step` or before, if any: the plan it flies at `step`.
  const PlanView* planInForce(RobotId robot, int step) const;
  /// Steps of which the viewer received `robot`'s command.
  std::int64_t commands(RobotId robot) const;
  /// Of those, the steps its agent flew its own greedy roll (no plan by its deadline).
  std::int64_t fallbackSteps(RobotId robot) const;
  /// Steps of which the viewer received `robot`'s plan.
  std::int64_t plansReceived(RobotId robot) const;
  /// Fallback steps of which the viewer received the plan: the coordinator made it, but it was
  /// not at the agent by the agent's deadline (late there, or lost on the way).
  std::int64_t latePlans(RobotId robot) const;
  /// Steps k whose plan and next pose the viewer has, at which `robot` did not fly the plan's
  /// first roll (the pose of k + 1 carries the roll flown from k): a fallback that chose another
  /// roll, or a command the simulator did not have in time (it holds the roll). The
  /// coordinator's off_plan_steps counts such a step once whichever UAV it was.
  std::int64_t offPlanSteps(RobotId robot) const;
  /// The viewer's own drop counts, if noted (a replay has none).
  const std::optional<runtime::DropCounters>& viewerDrops() const { return viewer_drops_; }
  /// Every process heard, by role and robot.
  const std::vector<ProcessHealth>& processes() const { return processes_; }
  const StepClockView& stepClock() const { return clock_; }
  /// The newest step with a pose of every UAV, or -1.
  int latestPoseStep() const;
  std::uint64_t version() const { return version_; }

 private:
  bool stepComplete(int step) const;

  MissionLayout layout_;
  std::map<RobotId, std::map<int, UavPose>> poses_;
  std::map<int, EstimateAtStep> estimates_;
  std::map<RobotId, PlanView> plans_;
  std::map<int, std::map<RobotId, PlanView>> plans_by_step_;
  std::map<RobotId, std::set<int>> command_steps_;
  std::map<RobotId, std::set<int>> fallback_steps_;
  std::optional<runtime::DropCounters> viewer_drops_;
  std::vector<ProcessHealth> processes_;
  StepClockView clock_;
  std::set<int> touched_steps_;  // steps updated since the last takeCompletedSteps()
  std::set<int> reported_steps_;
  std::set<int> touched_plan_steps_;
  std::set<int> reported_plan_steps_;
  std::uint64_t version_ = 0;
};

}  // namespace igmpc::viewer
