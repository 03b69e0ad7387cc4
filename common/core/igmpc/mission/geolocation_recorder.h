// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "igmpc/constraints/no_go_zone.h"
#include "igmpc/estimation/geolocation_belief.h"
#include "igmpc/mission/constraint_audit.h"
#include "igmpc/mission/mission_record.h"
#include "igmpc/models/uav_model.h"
#include "igmpc/planning/geolocation_planner.h"
#include "igmpc/simulation/geolocation_simulator.h"

namespace igmpc {

struct GeolocationMissionConfig;

/// What a step's planning contributes to the record (GeolocationRecorder::recordPlanning), apart
/// from the plan itself: what a restarted coordinator reads back from its journal.
struct PlanningSummary {
  double seconds = 0.0;              ///< Wall time of planning [s].
  int horizon_steps = 0;             ///< Steps the plan looked ahead.
  int doublings = 0;                 ///< Horizon doublings before the plan was found.
  bool timeout = false;              ///< The search hit its deadline (kTimeout).
  bool infeasible = false;           ///< No full-horizon sequence was feasible (kInfeasible).
  bool refinement_tried = false;     ///< The plan was given to the refiner.
  bool refinement_accepted = false;  ///< The refined plan was flown.
};

/// The summary of `result`, planned in `seconds` [s] of wall time.
PlanningSummary planningSummary(const GeolocationPlanningResult& result, double seconds);

/// Builds the MissionRecord of a geolocation mission step by step, so the in-process loop and the
/// distributed coordinator write the same run.json.
class GeolocationRecorder {
 public:
  /// A record of no step yet for the mission `config`, which must outlive the recorder.
  explicit GeolocationRecorder(const GeolocationMissionConfig& config);

  /// Poses, estimates and objective after the update of `step` (0 = the initial state).
  void recordState(int step, const std::vector<UavPose>& poses, const GeolocationBelief& belief);
  /// Appends a step's planning: planningSummary(result, seconds).
  void recordPlanning(const GeolocationPlanningResult& result, double seconds);
  /// Appends a step's planning: its time, horizon, and the doubling, timeout, infeasible and
  /// refinement counts.
  void recordPlanning(const PlanningSummary& planning);
  /// Step `step` was not planned centrally, or its planning is not known (a restarted
  /// coordinator): recorded as a zero PlanningSummary and listed in `unplanned_steps`.
  void recordUnplanned(int step);
  /// The poses or observations of step `step` could not be recovered (`missing_steps`).
  void recordMissing(int step);
  /// Audits the step each UAV flew from `poses` (step `step`) under `controls` against the
  /// constraints it was planned with (`region`: the area and the paper's zones of the belief at
  /// that step), and counts what broke them by cause (ConstraintAudit).
  void recordConstraints(int step, const std::vector<UavPose>& poses,
                         const std::vector<double>& controls, const SafeRegion& region);
  /// The step's planning budget and the wall time planning took [s] (recordDeadline).
  void recordDeadline(double budget_seconds, double planning_seconds);
  /// Appends the rolls applied in a step, one per UAV in scenario order [rad].
  void recordControls(const std::vector<double>& rolls);
  /// Appends a step's camera measurements.
  void recordObservations(const std::vector<CameraObservation>& observations);
  /// The zones of `region` as the initial zones (step 0).
  void recordInitialZones(const SafeRegion& region);
  /// The zones of `region`, those step `step` was planned with, if `step` is one of
  /// intermediateZoneSteps(the mission's steps) (MissionRecord::intermediate_zones).
  void recordZones(int step, const SafeRegion& region);

  /// The record so far (per-step lists up to the last step recorded), e.g. for a progress line.
  const MissionRecord& record() const { return record_; }

  /// Final matrices, final objective and zones; the recorder should not be used afterwards.
  MissionRecord finish(const GeolocationBelief& belief, const SafeRegion& final_region);

 private:
  const GeolocationMissionConfig& config_;
  MissionRecord record_;
  ConstraintAudit audit_;
  std::vector<int> zone_steps_;  // intermediateZoneSteps(config.steps)
};

}  // namespace igmpc
