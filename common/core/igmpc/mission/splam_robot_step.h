// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <random>
#include <vector>

#include "igmpc/estimation/ekf_slam.h"
#include "igmpc/mission/mission_record.h"
#include "igmpc/mission/splam_mission.h"
#include "igmpc/planning/plan.h"
#include "igmpc/planning/splam_prediction.h"

namespace igmpc {

/// What the SPLAM robot does in a step, the one place a SPLAM mission advances (issue 17): its
/// EKF-SLAM belief, planner, planner RNG, previous plan and run record. `igmpc run`
/// (runSplamMission) and the SPLAM agent process drive it with the same calls, so their records
/// are equal by construction: start() with step 0's observations, then per step plan() and
/// advance() with what the world gave, then finish().
class SplamRobotStep {
 public:
  /// The robot of `config` at step 0 (its prior, planner, planner seed and an empty record);
  /// `config` must outlive it.
  explicit SplamRobotStep(const SplamMissionConfig& config);

  /// Step 0: updates the prior with the first observations and records the state.
  void start(const std::vector<RangeBearingObservation>& observations, const PlanarPose& truth);
  /// Plans the step `step()` within `budget_seconds` and records the planning; returns the
  /// control to apply: the plan's first, or with no plan the escape control (turn in place at
  /// the fastest option's rate: no deeper into a zone that appeared around the robot).
  UnicycleControl plan(double budget_seconds);
  /// The planning problem of step `step()` (the prediction plan() searches): for a caller that
  /// plans with a planner of its own (the bench), then advances with controlOf() its plan.
  SplamPrediction problem() const;
  /// The control a plan of problem() applies: its first, or with no plan the escape control.
  UnicycleControl controlOf(const Plan<UnicycleControl>& plan) const {
    return plan.empty() ? escape_ : plan.controls.front().front();
  }
  /// The EKF-SLAM belief (estimate and covariance, eq. 8) after the last step advanced.
  const SlamBelief& belief() const { return belief_; }
  /// The control plan() returned satisfies every hard constraint of the step it was planned in.
  bool lastControlFeasible() const { return last_feasible_; }
  /// The robot flew `applied` (recorded); predicts, updates with the next step's observations
  /// and records the state with the true pose.
  void advance(const UnicycleControl& applied,
               const std::vector<RangeBearingObservation>& observations, const PlanarPose& truth);
  /// Steps advanced so far.
  int step() const { return step_; }
  /// The final matrices, objective and zones; before step T (a stopped mission) the record is
  /// marked interrupted with the steps done (markInterrupted).
  MissionRecord finish();

 private:
  void recordState(const PlanarPose& truth);
  void update(const std::vector<RangeBearingObservation>& observations);

  const SplamMissionConfig& config_;
  UnicycleModel motion_;
  RangeBearingSensor sensor_;
  EkfSlam filter_;
  std::mt19937_64 random_;
  std::vector<UnicycleControl> options_;
  UnicycleControl fixed_;
  UnicycleControl escape_;
  SlamBelief belief_;
  Plan<UnicycleControl> plan_;  // the last step's plan (empty before the first)
  MissionRecord record_;
  int step_ = 0;
  bool last_feasible_ = true;
};

}  // namespace igmpc
