// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "igmpc/constraints/no_go_zone.h"
#include "igmpc/estimation/information_filter.h"
#include "igmpc/mission/mission_record.h"
#include "igmpc/mission/objective_schedule.h"
#include "igmpc/planning/geolocation_planner.h"
#include "igmpc/simulation/geolocation_simulator.h"

namespace igmpc {

/// One UAV of a geolocation mission: its pose at step 0, airframe, camera and roll options.
struct GeolocationUavConfig {
  RobotId id;                        ///< The UAV.
  UavPose initial_pose;              ///< Its pose at step 0 [m, rad].
  UavParameters model;               ///< Its speed, bank and roll-rate limits.
  CameraParameters camera;           ///< Its camera's field of view and noise.
  std::vector<double> roll_options;  ///< Nw roll options [rad], in tie-break order.
  double fixed_roll = 0.0;           ///< Roll of the fixed strategy [rad].
};

/// One ground target of a geolocation mission: its true position and its prior.
struct GeolocationTargetConfig {
  TargetId id;                                         ///< The target.
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< Truth, world ENU [m].
  /// True if a prior estimate exists at step 0 (m_0 of Section 2.3); otherwise the target is
  /// initialised from its first observation.
  bool known_at_start = true;
  double prior_stddev_horizontal = 20.0;  ///< [m]
  double prior_stddev_vertical = 10.0;    ///< [m]
};

/// A whole geolocation mission, as a scenario file describes it (Section 4.2).
struct GeolocationMissionConfig {
  std::string name = "geolocation";        ///< The mission's name, as its record carries it.
  double step_seconds = 1.0;               ///< The length of a step [s].
  int steps = 50;                          ///< Steps T of the mission.
  std::uint64_t seed = 1;                  ///< The one seed of every random stream (MissionSeeds).
  std::vector<GeolocationUavConfig> uavs;  ///< The team, in scenario order.
  std::vector<GeolocationTargetConfig> targets;  ///< The targets.
  TargetInitialisation initialisation;  ///< How a target is initialised from its first observation.
  double safety_distance = 20.0;        ///< Added to each target's 95% ellipse major axis [m].
  /// Zones are widened by this many standard deviations of the next update's shift when
  /// planning (GeolocationPlannerConfig::zone_shift_sigmas); 0: the paper's zones only.
  double zone_shift_sigmas = 3.0;
  WorkingArea area;         ///< The box the UAVs must stay inside (eq. 2).
  int arc_samples = 4;      ///< Sub-points of each step's arc checked against the zones.
  PlannerSettings planner;  ///< How each step is planned.
  /// The objective of each phase of the mission, on the information (eq. 20 by default).
  std::vector<ObjectivePhase> objective_schedule{{0, Measure::kMinEigenvalue}};
};

/// Seeds of the independent random streams of a mission, derived from its one seed.
struct MissionSeeds {
  ///@{
  /// The seeds of the simulator's noise, the prior estimates' draw and the planner's stream.
  std::uint64_t simulator, prior, planner;
  ///@}
  /// The three seeds derived from `seed` (std::seed_seq).
  static MissionSeeds from(std::uint64_t seed);
};

/// The initial belief of a geolocation mission: every known target with an estimate drawn from
/// its prior around the truth and the prior's information.
GeolocationBelief initialGeolocationBelief(const GeolocationMissionConfig& config);
/// The planner configuration of the mission: its UAVs, fixed rolls, area, safety distance, zone
/// widening, step length, arc samples and planner settings.
GeolocationPlannerConfig geolocationPlannerConfig(const GeolocationMissionConfig& config);
/// The mission's ground truth at step 0: its UAVs and targets, seeded with the simulator seed.
GeolocationSimulator geolocationSimulator(const GeolocationMissionConfig& config);

/// One sentence per UAV that starts inside a no-go zone of the initial belief (its first steps
/// then count as start-inside violations): for the caller to show before the mission.
std::vector<std::string> startInsideZoneWarnings(const GeolocationMissionConfig& config);

/// Called after every step with (steps done, total).
using ProgressCallback = std::function<void(int, int)>;

/// Runs the receding-horizon loop in one process (Section 3.1): plan N steps, apply the first
/// control, observe, fuse, replan. Once `*stop` is true (a SIGINT) no further step starts, and
/// the record of the steps done is returned marked interrupted.
MissionRecord runGeolocationMission(const GeolocationMissionConfig& config,
                                    GeolocationRefiner* refiner = nullptr,
                                    const ProgressCallback& progress = {},
                                    const std::atomic<bool>* stop = nullptr);

}  // namespace igmpc
