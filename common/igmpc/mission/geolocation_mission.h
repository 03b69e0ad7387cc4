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

struct GeolocationUavConfig {
  RobotId id;
  UavPose initial_pose;
  UavParameters model;
  CameraParameters camera;
  std::vector<double> roll_options;  ///< Nw roll options [rad], in tie-break order.
  double fixed_roll = 0.0;           ///< Roll of the fixed strategy [rad].
};

struct GeolocationTargetConfig {
  TargetId id;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< Truth, world ENU [m].
  /// True if a prior estimate exists at step 0 (m_0 of Section 2.3); otherwise the target is
  /// initialised from its first observation.
  bool known_at_start = true;
  double prior_stddev_horizontal = 20.0;  ///< [m]
  double prior_stddev_vertical = 10.0;    ///< [m]
};

/// A whole geolocation mission, as a scenario file describes it (Section 4.2).
struct GeolocationMissionConfig {
  std::string name = "geolocation";
  double step_seconds = 1.0;
  int steps = 50;
  std::uint64_t seed = 1;
  std::vector<GeolocationUavConfig> uavs;
  std::vector<GeolocationTargetConfig> targets;
  TargetInitialisation initialisation;
  double safety_distance = 20.0;
  /// Zones are widened by this many standard deviations of the next update's shift when
  /// planning (GeolocationPlannerConfig::zone_shift_sigmas); 0: the paper's zones only.
  double zone_shift_sigmas = 3.0;
  WorkingArea area;
  int arc_samples = 4;
  PlannerSettings planner;
  std::vector<ObjectivePhase> objective_schedule{{0, Measure::kMinEigenvalue}};
};

/// Seeds of the independent random streams of a mission, derived from its one seed.
struct MissionSeeds {
  std::uint64_t simulator, prior, planner;
  static MissionSeeds from(std::uint64_t seed);
};

/// The initial belief of a geolocation mission: every known target with an estimate drawn from
/// its prior around the truth and the prior's information.
GeolocationBelief initialGeolocationBelief(const GeolocationMissionConfig& config);
GeolocationPlannerConfig geolocationPlannerConfig(const GeolocationMissionConfig& config);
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
