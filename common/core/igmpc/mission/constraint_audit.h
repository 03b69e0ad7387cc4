// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "igmpc/constraints/no_go_zone.h"
#include "igmpc/core/ids.h"
#include "igmpc/models/uav_model.h"

namespace igmpc {

/// Why a UAV's step broke a hard constraint in force when it was planned.
enum class ViolationCause {
  kAvoidable,     ///< Some admissible roll of that step would have kept clear (a choice).
  kStartInside,   ///< The UAV has been inside this zone since step 0 (it started there), or
                  ///< entered it in step 0 where no admissible roll kept clear.
  kEstimateJump,  ///< No admissible roll could keep clear, after an update moved a zone
                  ///< out of its previous disc within the last few steps.
};

/// "avoidable", "start_inside" or "estimate_jump" (run.json's word).
const char* violationCauseName(ViolationCause cause);

/// One UAV-step that broke a constraint: a target's zone, or (no target) the working area.
struct ViolationEvent {
  int step = 0;                    ///< The step k the UAV flew from.
  RobotId robot;                   ///< The UAV.
  std::optional<TargetId> target;  ///< The zone's target; none for the working area.
  ViolationCause cause = ViolationCause::kAvoidable;  ///< Why it broke the constraint.
  double depth = 0.0;  ///< How far inside the zone, or outside the area, the step went [m].
};

/// Counts of UAV-steps by cause; `area` counts steps that left (or stayed outside) the area.
struct ViolationCounts {
  int avoidable = 0;      ///< Zone events of cause ViolationCause::kAvoidable.
  int start_inside = 0;   ///< Zone events of cause ViolationCause::kStartInside.
  int estimate_jump = 0;  ///< Zone events of cause ViolationCause::kEstimateJump.
  int area = 0;           ///< Steps that left, or stayed outside, the working area.
};

/// Audits every executed step of a geolocation mission against the constraints it was planned
/// with: the working area and the paper's no-go zones of the belief at that step (not the
/// planner's widened ones). The flown arc is sampled finely from the model. A step that enters
/// a zone is avoidable if any of a sweep of admissible rolls (bank and roll-rate limits) would
/// have kept clear of every zone, and of the area if it started inside; otherwise it is an
/// estimate jump if some zone moved out of its previous disc (or appeared) in the last
/// kJumpMemory steps, else avoidable (an earlier choice led into a pocket). A step that starts
/// inside a zone takes the cause that put the UAV there: start inside at step 0, the cause of
/// the step that entered it, or an estimate jump if the zone moved over the UAV between two
/// steps; it is avoidable instead if it ends nearer the zone's centre when some admissible roll
/// would not have. tests/checker has an independent implementation of the same rules.
class ConstraintAudit {
 public:
  static constexpr int kJumpMemory = 8;   ///< Steps a zone's move is remembered for.
  static constexpr int kArcSamples = 32;  ///< Sub-points of each flown step's arc checked.
  static constexpr int kRollSweep = 41;   ///< Rolls swept from the admissible range per step.

  /// An audit of the UAVs `robots` with kinematics `models` (one per robot) and steps of
  /// `step_seconds` [s]; throws InvalidArgument if the counts differ.
  ConstraintAudit(std::vector<RobotId> robots, std::vector<UavModel> models, double step_seconds);

  /// Audits the step from `poses` (step `step`) under `controls` against `region`; returns the
  /// events it found (also kept in events()).
  std::vector<ViolationEvent> audit(int step, const std::vector<UavPose>& poses,
                                    const std::vector<double>& controls, const SafeRegion& region);

  /// The UAV-steps found so far, by cause.
  const ViolationCounts& counts() const { return counts_; }
  /// Every event found so far, in the order found.
  const std::vector<ViolationEvent>& events() const { return events_; }
  /// Steps with at least one event.
  int violatingSteps() const { return violating_steps_; }

 private:
  std::vector<Eigen::Vector2d> arc(std::size_t uav, const UavPose& pose, double roll) const;
  std::vector<double> admissibleRolls(std::size_t uav, const UavPose& pose) const;
  bool zonesMovedRecently(int step) const;

  std::vector<RobotId> robots_;
  std::vector<UavModel> models_;
  double step_seconds_;
  ViolationCounts counts_;
  std::vector<ViolationEvent> events_;
  int violating_steps_ = 0;
  std::map<TargetId, NoGoZone> last_zones_;  ///< By target: the zones of the last audited step.
  std::map<TargetId, int> zone_moved_at_;    ///< By target: the last step its zone moved out.
  /// (UAV, target) -> why the UAV is inside that zone, while it is.
  std::map<std::pair<std::size_t, TargetId>, ViolationCause> inside_because_;
};

}  // namespace igmpc
