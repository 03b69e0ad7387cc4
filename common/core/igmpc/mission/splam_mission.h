// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "igmpc/constraints/no_go_zone.h"
#include "igmpc/estimation/ekf_slam.h"
#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/mission/mission_record.h"
#include "igmpc/mission/objective_schedule.h"
#include "igmpc/planning/planner_settings.h"
#include "igmpc/simulation/splam_simulator.h"

namespace igmpc {

/// A whole SPLAM mission, as a scenario file describes it (Section 4.1).
struct SplamMissionConfig {
  std::string name = "splam";  ///< The mission's name, as its record carries it.
  double step_seconds = 0.4;   ///< The length of a step [s].
  int steps = 1000;            ///< Steps T of the mission.
  std::uint64_t seed = 1;      ///< The one seed of every random stream (MissionSeeds).
  RobotId robot{0};            ///< The robot.
  PlanarPose initial_pose = PlanarPose::Zero();  ///< True and estimated pose at step 0 [m, m, rad].
  /// The covariance of the initial pose estimate [m^2, rad^2].
  Eigen::Matrix3d initial_covariance = Eigen::Matrix3d::Identity() * 1e-6;
  double velocity = 0.5;                  ///< Forward speed of every option [m/s].
  std::vector<double> turn_rate_options;  ///< Nw turn rates [rad/s], in tie-break order.
  double fixed_turn_rate = 0.0;           ///< Turn rate of the fixed strategy [rad/s].
  Eigen::Matrix2d control_noise = Eigen::Matrix2d::Identity() * 0.01;  ///< Sigma.
  /// The simulated robot's control noise is this times Sigma; the filter and planner keep Sigma.
  /// 1: the filter's model is exact; 0: the robot follows its controls exactly (a study of how
  /// much the realised noise, rather than the modelled one, costs the planner).
  double simulated_noise_scale = 1.0;
  RangeBearingParameters sensor;           ///< The range-bearing sensor.
  std::vector<SimulatedFeature> features;  ///< The point features and their true positions.
  double safety_distance = 0.3;            ///< Added to each feature's 95% ellipse [m].
  WorkingArea area;                        ///< The box the robot must stay inside.
  PlannerSettings planner;                 ///< How each step is planned.
  /// The objective of each phase of the mission, on the covariance (trace per row by default).
  std::vector<ObjectivePhase> objective_schedule{{0, Measure::kTracePerRow}};
};

/// The simulated world of a SPLAM mission: the true robot, moved with `simulated_noise_scale`
/// times the control noise Sigma, the features and the sensor, drawn from the simulator's seed.
/// The one world of `igmpc run`, the simulator process and the bench.
SplamSimulator splamWorld(const SplamMissionConfig& config);

/// The hard constraints of a SPLAM step: the working area and one no-go zone per mapped feature
/// (its 95% ellipse from the belief plus the safety distance).
SafeRegion splamSafeRegion(const SlamBelief& belief, const SplamMissionConfig& config);

/// Runs SPLAM in one process: EKF-SLAM estimation and receding-horizon planning (Section 4.1).
/// Once `*stop` is true no further step starts: the record of the steps done, marked interrupted.
MissionRecord runSplamMission(const SplamMissionConfig& config,
                              const ProgressCallback& progress = {},
                              const std::atomic<bool>* stop = nullptr);

}  // namespace igmpc
