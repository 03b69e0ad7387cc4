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
  RobotId id;
  UavParameters model;
  CameraParameters camera;
  UavPose initial_pose;
};

/// A ground target's true position.
struct SimulatedTarget {
  TargetId id;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

/// One noisy camera measurement (eq. 5) made at `step`.
struct CameraObservation {
  int step = 0;
  RobotId robot;
  TargetId target;
  Eigen::Vector2d measurement = Eigen::Vector2d::Zero();  ///< (bearing, elevation) [rad].
};

/// Ground truth of the geolocation mission: UAVs fly the commanded rolls exactly (their poses are
/// GPS-known, Section 2.2.2), cameras measure every target in view with Gaussian noise drawn from
/// one seeded std::mt19937_64, in robot order then target order.
class GeolocationSimulator {
 public:
  GeolocationSimulator(std::vector<SimulatedUav> uavs, std::vector<SimulatedTarget> targets,
                       double step_seconds, std::uint64_t seed);

  int step() const { return step_; }
  const std::vector<UavPose>& poses() const { return poses_; }
  const std::vector<SimulatedUav>& uavs() const { return uavs_; }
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
