// SPDX-License-Identifier: Apache-2.0
#pragma once

// An independent checker of geolocation run records (run.json), for the stress command and the
// tests. It shares no model, sensor or filter code with the library: the coordinated turn is
// integrated in its closed circular form, the camera's axes are built from rotations, the
// measurement Jacobian is taken by central differences, and the information filter (eqs. 16-17)
// and the no-go zones (Section 4.2.2) are replayed from the recorded observations. What it
// takes from the scenario is only data (MissionSpec).

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace igmpc::check {

struct UavSpec {
  int id = 0;
  double speed = 0.0;            ///< [m/s]
  double bank_limit = 0.0;       ///< [rad]
  double roll_rate_limit = 0.0;  ///< [rad per step]; infinity for none.
  double half_field_of_view = 0.0;
  double bearing_stddev = 0.0;
  double elevation_stddev = 0.0;
};

struct TargetSpec {
  int id = 0;
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();
  bool known_at_start = true;
  double prior_stddev_horizontal = 0.0;
  double prior_stddev_vertical = 0.0;
};

/// What a run depends on besides its record: the scenario's data.
struct MissionSpec {
  double step_seconds = 0.0;
  double safety_distance = 0.0;
  Eigen::Vector2d area_min = Eigen::Vector2d::Zero();
  Eigen::Vector2d area_max = Eigen::Vector2d::Zero();
  double ground_height = 0.0;
  double ground_height_stddev = 10.0;
  double regulariser = 1e-9;
  std::vector<UavSpec> uavs;
  std::vector<TargetSpec> targets;
};

/// Why a step entered a no-go zone (the zones of the belief the step was planned with).
enum class ZoneCause {
  kAvoidable,     ///< Some admissible roll of that step would have kept clear of every zone.
  kStartInside,   ///< The UAV has been inside this zone since step 0, or entered it in step 0
                  ///< where no admissible roll kept clear (the start left no choice).
  kEstimateJump,  ///< No admissible roll could keep clear, and a zone had moved out of its
                  ///< previous disc within the last kJumpMemory steps; or the zone moved over
                  ///< the UAV between two steps (and it has been inside since).
  kTrapped,       ///< No admissible roll could keep clear, yet no zone had moved: an earlier
                  ///< choice led into a pocket. Counted with the avoidable ones.
};

std::string zoneCauseName(ZoneCause cause);

struct Finding {
  int step = 0;
  int robot = 0;
  std::string what;
};

struct Verdict {
  int steps = 0;
  int robots = 0;
  /// Recorded pose k + 1 differs from the closed-form turn from pose k under control k.
  int kinematic_errors = 0;
  /// A control beyond the bank limit or the roll-rate limit.
  int limit_errors = 0;
  /// Steps (per UAV) whose flown arc leaves the area, and of those the ones that started inside.
  int area_steps_outside = 0;
  int area_exits = 0;
  /// The exits by cause, in ZoneCause order, judged as zone entries are: avoidable when some
  /// admissible roll would have kept inside the area and clear of every zone; else start inside
  /// at step 0, estimate jump when a zone had moved or appeared within the last kJumpMemory
  /// steps (the exit traded for a zone the plan could not foresee), trapped otherwise.
  int area_exits_by_cause[4] = {0, 0, 0, 0};
  /// Of the steps outside, those that start outside and fly a return: the end heading points
  /// into the area, or the roll turns as hard as the bank and roll-rate limits allow.
  int area_steps_returning = 0;
  /// Steps (per UAV) whose flown arc enters a zone, by cause (ZoneCause order).
  int zone_steps[4] = {0, 0, 0, 0};
  double deepest_zone_entry = 0.0;  ///< [m] inside the zone's radius, over all violations.
  /// A recorded observation of a target outside the field of view, or a target inside it (by a
  /// margin) with no observation.
  int field_of_view_errors = 0;
  /// Replayed estimate or information differing from the record.
  int estimate_mismatches = 0;
  double largest_estimate_difference = 0.0;  ///< [m]
  int non_finite_numbers = 0;
  /// Sum over observations of the squared measurement error against the truth, over the noise
  /// variance (chi-square with 2 degrees of freedom per observation: about 2 on average).
  double measurement_chi2 = 0.0;
  int observations = 0;
  /// The first findings, for a message (at most kMaxFindings).
  std::vector<Finding> findings;

  int avoidableZoneSteps() const { return zone_steps[0] + zone_steps[3]; }
  int avoidableAreaExits() const { return area_exits_by_cause[0] + area_exits_by_cause[3]; }
  /// Nothing wrong that a planner or the record could have avoided.
  bool clean() const;
  std::string summary() const;
};

/// Checks a geolocation run.json against the scenario's data. Throws std::runtime_error if the
/// record is not a geolocation record of the scenario (sizes, ids).
Verdict checkGeolocationRun(const nlohmann::json& run, const MissionSpec& spec);

}  // namespace igmpc::check
