// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <map>
#include <random>
#include <vector>

#include "igmpc/estimation/geolocation_belief.h"
#include "igmpc/estimation/information_filter.h"
#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/mission/geolocation_recorder.h"
#include "igmpc/mission/geolocation_step.h"
#include "igmpc/planning/geolocation_planner.h"

namespace igmpc {

/// What a step k -> k + 1 gives the run record besides the fused belief.
struct GeolocationStepRecord {
  int step = 0;                     ///< The step k.
  std::vector<UavPose> poses;       ///< Step k, in scenario order.
  std::vector<UavPose> next_poses;  ///< Step k + 1 (their rolls are the controls applied).
  std::vector<CameraObservation> observations;  ///< Of step k + 1.
  /// False: the step was not planned centrally, or its planning is not known (recordUnplanned).
  bool planned = true;
  PlanningSummary planning;     ///< How the step was planned (when `planned`).
  double budget_seconds = 0.0;  ///< The planning budget (1e9 or more: none).
};

/// What one step of the team sends the fusion centre (eqs. 16-17): contributions linearised at
/// the fused belief of the step before, detections of targets it does not hold, and each UAV's
/// camera and pose, with which a detection initialises its target.
struct TeamStepOutput {
  std::vector<InformationContribution> contributions;  ///< Of every UAV, for known targets.
  std::vector<CameraObservation> detections;           ///< Of targets the belief does not hold.
  std::map<RobotId, RobotView> views;                  ///< Each UAV's camera and pose, by robot id.
};

/// The one place a geolocation mission advances (issue 17): the central planner, the fused
/// belief (eq. 15), the planner's random stream, the previous plan and the run record.
/// `igmpc run` (runGeolocationMission), the coordinator process and the bench workloads drive
/// it with the same calls: start(), then per step plan() and advance(), then finish(); so their
/// records are equal by construction.
class GeolocationFusionCentre {
 public:
  /// The mission `config` at step 0: its planner (with `refiner`, may be null), initial belief,
  /// planner seed and an empty record. `config` and `refiner` must outlive it.
  GeolocationFusionCentre(const GeolocationMissionConfig& config,
                          GeolocationRefiner* refiner = nullptr);

  /// The central planner.
  const GeolocationPlanner& planner() const { return planner_; }
  /// The fused belief of the current step (eq. 15).
  const GeolocationBelief& belief() const { return belief_; }
  /// The step the next plan() is for.
  int step() const { return step_; }
  /// The recorder, for a restarted coordinator recording the steps it rebuilds.
  GeolocationRecorder& recorder() { return recorder_; }

  /// Records the state of step `step` (0 on a fresh start) and, at step 0, the initial zones.
  void start(const std::vector<UavPose>& poses);

  /// A planned step: the planner's result, the first controls to fly and what planning took.
  struct PlannedStep {
    GeolocationPlanningResult result;  ///< The planner's result.
    std::vector<double> controls;      ///< The roll to fly now, one per UAV [rad].
    double seconds = 0.0;              ///< Wall time of planning [s].
    double budget_seconds = 0.0;       ///< The planning budget it was given [s].
  };
  /// Plans step step() from `poses` within `budget_seconds` (cancelled when `*cancel` turns
  /// true: a stop request), flying on the previous plan where it ties (keepCommittedPlanOnTies).
  PlannedStep plan(const std::vector<UavPose>& poses, double budget_seconds,
                   const std::atomic<bool>* cancel = nullptr);

  /// The team's output for the step to come, as `igmpc run` computes it: each UAV's camera
  /// observations of `observations` at its pose of `poses`, linearised at belief().
  TeamStepOutput teamOutput(const std::vector<UavPose>& poses,
                            const std::vector<CameraObservation>& observations) const;

  /// Step k -> k + 1: fuses `team` into the belief and records the step (`record`, audited
  /// against the zones of the belief of step k, which are also kept when k is one of
  /// intermediateZoneSteps()) and the state of step k + 1.
  void advance(const GeolocationStepRecord& record, const TeamStepOutput& team);

  /// The final matrices, objective and zones; before step T (a stopped mission) the record is
  /// marked interrupted with the steps done (markInterrupted).
  MissionRecord finish();

 private:
  const GeolocationMissionConfig& config_;
  GeolocationPlanner planner_;
  GeolocationBelief belief_;
  std::mt19937_64 random_;
  Plan<double> previous_;  // the last step's plan (empty before the first)
  GeolocationRecorder recorder_;
  int step_ = 0;
};

}  // namespace igmpc
