// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "igmpc/constraints/no_go_zone.h"
#include "igmpc/core/ids.h"
#include "igmpc/mission/constraint_audit.h"
#include "igmpc/mission/record_provenance.h"
#include "igmpc/planning/planner_settings.h"

namespace igmpc {

/// Per-step trajectory of one robot. Geolocation poses are (x, y, altitude, heading, roll),
/// controls (roll); SPLAM poses are (x, y, heading), controls (velocity, turn_rate).
struct RobotTrack {
  RobotId id;                                        ///< The robot.
  std::vector<std::vector<double>> poses;            ///< Steps 0..T (true poses).
  std::vector<std::vector<double>> estimated_poses;  ///< SPLAM only: filter mean, steps 0..T.
  std::vector<std::vector<double>> controls;         ///< Steps 0..T-1 (applied).
};

/// One target or feature: truth, per-step estimate and the final uncertainty matrix.
struct TargetTrack {
  TargetId id;                ///< The target or feature.
  std::vector<double> truth;  ///< 3 numbers (geolocation) or 2 (SPLAM).
  /// Per step 0..T; empty where the target was not yet detected.
  std::vector<std::vector<double>> estimates;
  /// Final information (geolocation) or covariance (SPLAM) block, row-major (9 or 4 numbers);
  /// empty if never detected.
  std::vector<double> final_matrix;
};

/// One measurement as the record keeps it.
struct ObservationRecord {
  int step = 0;                ///< The step it was made at (after that step's motion).
  RobotId robot;               ///< The robot that measured.
  TargetId target;             ///< The target or feature measured.
  std::vector<double> values;  ///< (bearing, elevation) or (range, bearing) [rad, m].
};

/// One no-go zone as the record keeps it (NoGoZone).
struct ZoneRecord {
  TargetId target;  ///< The target or feature the zone surrounds.
  ///@{
  /// Centre (the target's estimate) and radius (the major semi-axis of the horizontal 95%
  /// ellipse plus the safety distance) [m].
  double centre_x = 0.0, centre_y = 0.0, radius = 0.0;
  ///@}
};

/// The no-go zones in force at one step: those the step was planned with (the paper's zones of
/// the belief after the update of that step).
struct ZonesAtStep {
  int step = 0;                   ///< The step k, 0 < k < T.
  std::vector<ZoneRecord> zones;  ///< One per target then estimated.
};

/// How many intermediate zone snapshots a geolocation record keeps (intermediateZoneSteps).
inline constexpr int kIntermediateZoneSnapshots = 3;

/// The steps between 0 and `steps` at which a geolocation record keeps its intermediate zones:
/// round(i * steps / 4) for i = 1..kIntermediateZoneSnapshots, the ones strictly between 0 and
/// `steps` and without repeats (none for fewer than 2 steps), in increasing order.
std::vector<int> intermediateZoneSteps(int steps);

/// Everything a mission produced, written as run.json by the I/O layer (docs/run-record.md).
struct MissionRecord {
  std::string scenario;  ///< The scenario's name.
  std::string mission;   ///< "geolocation" or "splam".
  std::string strategy;  ///< "mpc", "greedy", "fixed" or "random".
  int horizon = 0;  ///< Steps the strategy looks ahead: N (mpc), 1 (greedy), 0 (fixed, random).
  int options = 0;  ///< Nw: control options of the first robot.
  std::uint64_t seed = 0;     ///< The mission's seed.
  int steps = 0;              ///< T: steps run.
  double step_seconds = 0.0;  ///< The length of a step [s].
  std::string matrix_kind;    ///< "information" or "covariance".

  std::vector<std::string> objective_names;  ///< Objective in force at each step 0..T.
  std::vector<double> objective_values;      ///< Its value after the update of step 0..T.
  std::string final_objective_name;          ///< The mission's reported measure.
  double final_objective_value = 0.0;        ///< Its value of the final belief.

  std::vector<double> planning_seconds;  ///< Per step 0..T-1.
  std::vector<int> horizon_steps;        ///< Steps the plan of each step looked ahead.
  /// Steps at which some robot broke a hard constraint in force when the step was planned, for
  /// any cause (geolocation: see `violations`; SPLAM: the applied control was infeasible).
  int constraint_violations = 0;
  /// Geolocation: UAV-steps by cause (ConstraintAudit), and each of them.
  ViolationCounts violations;
  std::vector<ViolationEvent> violation_events;  ///< Geolocation: each violating UAV-step.
  int horizon_doublings = 0;     ///< Horizon doublings summed over all steps (Section 3.3.1).
  int planner_timeouts = 0;      ///< Steps whose search hit its deadline.
  int infeasible_steps = 0;      ///< Steps no full-horizon sequence met the hard constraints.
  int refinements_tried = 0;     ///< Steps whose plan was given to the refiner.
  int refinements_accepted = 0;  ///< Of those, steps whose refined plan was flown.

  // Deadlines (recordDeadline), per step 0..T-1.
  /// The planning budget of step k [s]; 0 where none was set.
  std::vector<double> deadline_seconds;
  /// planning_seconds[k] <= deadline_seconds[k] (timing: empty when written without it).
  std::vector<bool> deadline_met;
  /// max(0, planning_seconds[k] - deadline_seconds[k]) [s] (timing).
  std::vector<double> deadline_overrun_seconds;
  int deadlines_missed = 0;  ///< Steps whose deadline was not met (timing).

  // Distributed runs after a coordinator restart (docs/run-record.md, "Gaps").
  /// Steps 0..T-1 no coordinator planned (the agents flew their own fallback) or whose planning
  /// this record does not know: planning_seconds 0, horizon_steps 0, no deadline there.
  std::vector<int> unplanned_steps;
  /// Steps 0..T whose poses or observations could not be recovered: their poses repeat the last
  /// known step and their observations are left out. `igmpc report` refuses such a record unless
  /// asked (--allow-gaps).
  std::vector<int> missing_steps;

  ///@{
  /// The working area's corners [m].
  double area_min_x = 0.0, area_min_y = 0.0, area_max_x = 0.0, area_max_y = 0.0;
  ///@}
  std::vector<RobotTrack> robots;               ///< One per robot, in scenario order.
  std::vector<TargetTrack> targets;             ///< One per target or feature, in scenario order.
  std::vector<ObservationRecord> observations;  ///< Every measurement, in the order made.
  std::vector<ZoneRecord> initial_zones;        ///< The no-go zones at step 0.
  std::vector<ZoneRecord> final_zones;          ///< The no-go zones at the end.
  /// Geolocation: the zones at intermediateZoneSteps(planned steps), the ones the mission reached;
  /// empty for SPLAM and in records of version 3 or older.
  std::vector<ZonesAtStep> intermediate_zones;
  /// Set by the program that writes the record; empty from the library alone.
  RecordProvenance provenance;
  /// The mission was stopped (SIGINT/SIGTERM) before its end: the record holds the `steps` done
  /// of the `planned_steps` the scenario asked for.
  bool interrupted = false;
  int planned_steps = 0;  ///< Set when interrupted.
};

/// A record of no step yet, for the recorders of both missions: what was run (the scenario's
/// name, `mission` "geolocation" or "splam", the strategy and the horizon it looks ahead: greedy
/// 1, mpc N, fixed and random 0), `options` per robot, the seed, the length, `matrix_kind` and the
/// working area.
MissionRecord newMissionRecord(const std::string& scenario, const std::string& mission,
                               const PlannerSettings& planner, int options, std::uint64_t seed,
                               int steps, double step_seconds, const std::string& matrix_kind,
                               const WorkingArea& area);

/// Marks `record` as a mission stopped after `steps_done` of its steps: `steps` becomes the
/// steps done (the per-step lists hold those), `planned_steps` what was asked for.
void markInterrupted(int steps_done, MissionRecord* record);

/// The zones of `region` as they are recorded (initial_zones, final_zones).
std::vector<ZoneRecord> zoneRecords(const SafeRegion& region);

/// Appends one step's deadline to `record`: the budget the planner was given [s] (1e9 or more:
/// none, recorded as 0) and the wall time it took [s].
void recordDeadline(double budget_seconds, double planning_seconds, MissionRecord* record);

}  // namespace igmpc
