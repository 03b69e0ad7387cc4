// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "igmpc/core/ids.h"
#include "igmpc/models/uav_model.h"
#include "igmpc/sensors/bearing_elevation_camera.h"

namespace igmpc {

/// A simulated UAV: its id, kinematics, camera and initial pose.
struct SimulatedUav {
  RobotId id;               ///< The UAV.
  UavParameters model;      ///< Its speed, bank and roll-rate limits.
  CameraParameters camera;  ///< Its camera's field of view and noise.
  UavPose initial_pose;     ///< Its pose at step 0.
};

/// A ground target's true position.
struct SimulatedTarget {
  TargetId id;                                         ///< The target.
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< World ENU [m].
};

/// Ground truth of the geolocation mission: UAVs fly the commanded rolls exactly (their poses are
/// GPS-known, Section 2.2.2), cameras measure every target in view with Gaussian noise drawn from
/// one seeded std::mt19937_64, in robot order then target order.
class GeolocationSimulator {
 public:
  /// The world at step 0: every UAV at its initial pose; a step lasts `step_seconds` [s]; the
  /// noise stream is seeded with `seed`.
  GeolocationSimulator(std::vector<SimulatedUav> uavs, std::vector<SimulatedTarget> targets,
                       double step_seconds, std::uint64_t seed);

  /// The current step k (0 before the first advance).
  int step() const { return step_; }
  /// The true pose of every UAV at the current step, in the order of uavs().
  const std::vector<UavPose>& poses() const { return poses_; }
  /// The simulated UAVs.
  const std::vector<SimulatedUav>& uavs() const { return uavs_; }
  /// The targets and their true positions.
  const std::vector<SimulatedTarget>& targets() const { return targets_; }

  /// Flies every UAV one step with its roll command (one per UAV, in order) and advances the step.
  void advance(const std::vector<double>& roll_commands);

  /// The measurements of the current step (after `advance`).
  std::vector<CameraObservation> observe();

 private:
  std::vector<SimulatedUav> uavs_;
  std::vector<UavModel> models_;
  std::vector<BearingElevationCamera> cameras_;
  std::vector<SimulatedTarget> targets_;
  std::vector<UavPose> poses_;
  double step_seconds_;
  int step_ = 0;
  std::mt19937_64 random_;
};

}  // namespace igmpc
