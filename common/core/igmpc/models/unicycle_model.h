// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>

namespace igmpc {

/// Control of a unicycle robot, constant over one step [m/s, rad/s].
struct UnicycleControl {
  double velocity = 0.0;   ///< Forward speed v [m/s].
  double turn_rate = 0.0;  ///< Turn rate w, counter-clockwise [rad/s].

  /// Equal when both components are equal.
  friend bool operator==(const UnicycleControl&, const UnicycleControl&) = default;
};

/// Planar robot pose (x, y, heading) in the world frame [m, m, rad]; heading counter-clockwise
/// from +x.
using PlanarPose = Eigen::Vector3d;

/// Unicycle kinematics with additive Gaussian noise on the controls (eq. 1, Section 4.1),
/// discretised with the forward Euler step used by EKF-SLAM:
///   x+ = x + (v + dv) dt cos(theta), y+ = y + (v + dv) dt sin(theta),
///   theta+ = theta + (w + dw) dt.
class UnicycleModel {
 public:
  /// `control_noise_covariance` is Sigma: the covariance of (dv, dw) [(m/s)^2, (rad/s)^2].
  /// Throws InvalidArgument unless it is finite with non-negative variances.
  explicit UnicycleModel(const Eigen::Matrix2d& control_noise_covariance);

  /// Sigma, the covariance of the control noise (dv, dw) [(m/s)^2, (rad/s)^2].
  const Eigen::Matrix2d& controlNoiseCovariance() const { return noise_covariance_; }

  /// Propagates the pose over `dt` [s] with noise (dv, dw). `J_pose` receives F1 = d pose+ /
  /// d pose, `J_noise` receives F2 = d pose+ / d (dv, dw) (eq. 11).
  PlanarPose propagate(const PlanarPose& pose, const UnicycleControl& control, double dt,
                       const Eigen::Vector2d& noise = Eigen::Vector2d::Zero(),
                       Eigen::Matrix3d* J_pose = nullptr,
                       Eigen::Matrix<double, 3, 2>* J_noise = nullptr) const;

 private:
  Eigen::Matrix2d noise_covariance_;
};

}  // namespace igmpc
