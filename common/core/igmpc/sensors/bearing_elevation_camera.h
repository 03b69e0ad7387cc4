// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "igmpc/core/ids.h"
#include "igmpc/models/uav_model.h"

namespace igmpc {

/// Camera rigidly mounted on the UAV's belly, looking along the body's down axis, so its view
/// moves with roll (Fig. 2b). See docs/models.md for the frames.
///
/// Sensor frame S (right-handed): x_s along the body down axis (the optical axis), y_s along the
/// body left axis, z_s along the body forward axis; with heading psi and roll phi (left wing down
/// positive, zero pitch), in world ENU coordinates:
///   forward f = (cos psi, sin psi, 0)
///   left    l = cos(phi) (-sin psi, cos psi, 0) - sin(phi) (0, 0, 1)
///   down    d = -sin(phi) (-sin psi, cos psi, 0) - cos(phi) (0, 0, 1)
/// For the line of sight r = target - uav (world) with components a = r.d, b = r.l, c = r.f:
///   bearing   = atan2(b, a)                 (rotation about the forward axis)
///   elevation = atan2(c, sqrt(a^2 + b^2))   (tilt towards the forward axis)
/// Both are zero on the optical axis and smooth across the whole field of view.
/// A target is visible when the angle between r and d is at most the half field of view.
struct CameraParameters {
  double half_field_of_view = 0.2618;  ///< [rad]; the paper's +-15 degrees.
  double bearing_stddev = 0.0175;      ///< [rad].
  double elevation_stddev = 0.0175;    ///< [rad].
};

/// The three sensor axes in the world frame (rows: down, left, forward).
template <typename T>
Eigen::Matrix<T, 3, 3> cameraAxes(const T& heading, const T& roll) {
  using std::cos;
  using std::sin;
  const T ch = cos(heading), sh = sin(heading), cr = cos(roll), sr = sin(roll);
  Eigen::Matrix<T, 3, 3> axes;
  axes << sr * sh, -sr * ch, -cr,  // down
      -cr * sh, cr * ch, -sr,      // left
      ch, sh, T(0.0);              // forward
  return axes;
}

/// h (eq. 5) and, if requested, H = dh/d target for a line of sight expressed in sensor axes.
template <typename T>
Eigen::Matrix<T, 2, 1> bearingElevation(const Eigen::Matrix<T, 3, 3>& axes,
                                        const Eigen::Matrix<T, 3, 1>& line_of_sight,
                                        Eigen::Matrix<T, 2, 3>* H = nullptr) {
  using std::atan2;
  using std::sqrt;
  const Eigen::Matrix<T, 3, 1> s = axes * line_of_sight;  // (a, b, c)
  const T planar2 = s(0) * s(0) + s(1) * s(1);
  const T planar = sqrt(planar2);
  Eigen::Matrix<T, 2, 1> z(atan2(s(1), s(0)), atan2(s(2), planar));
  if (H != nullptr) {
    const T range2 = planar2 + s(2) * s(2);
    Eigen::Matrix<T, 2, 3> ds;                      // d(bearing, elevation)/d(a, b, c)
    ds << -s(1) / planar2, s(0) / planar2, T(0.0),  //
        -s(2) * s(0) / (planar * range2), -s(2) * s(1) / (planar * range2), planar / range2;
    *H = ds * axes;
  }
  return z;
}

/// The roll-mounted bearing/elevation camera of the geolocation mission.
class BearingElevationCamera {
 public:
  /// Throws InvalidArgument unless half_field_of_view is in (0, pi/2) and both noise standard
  /// deviations are > 0.
  explicit BearingElevationCamera(const CameraParameters& parameters);

  /// The field of view and noise it was built with.
  const CameraParameters& parameters() const { return parameters_; }

  /// Predicted measurement (bearing, elevation) [rad] of a target at `target` seen from `pose`;
  /// `H` receives the 2x3 Jacobian with respect to the target position.
  Eigen::Vector2d observe(const UavPose& pose, const Eigen::Vector3d& target,
                          Eigen::Matrix<double, 2, 3>* H = nullptr) const;

  /// True if the target lies inside the field of view cone (membership of J_i(k), eq. 3).
  bool visible(const UavPose& pose, const Eigen::Vector3d& target) const;

  /// Visibility for a line of sight (target - uav, world) and the sensor axes of the pose
  /// (`cameraAxes`), for callers that test many targets from one pose.
  bool visible(const Eigen::Matrix3d& axes, const Eigen::Vector3d& line_of_sight) const {
    const double along_axis = axes.row(0).dot(line_of_sight);
    return along_axis > 0.0 &&
           along_axis * along_axis >= cos2_half_field_of_view_ * line_of_sight.squaredNorm();
  }

  /// H^T R^-1 H for a line of sight and the pose's sensor axes (eq. 26's increment).
  Eigen::Matrix3d information(const Eigen::Matrix3d& axes,
                              const Eigen::Vector3d& line_of_sight) const {
    Eigen::Matrix<double, 2, 3> H;
    bearingElevation<double>(axes, line_of_sight, &H);
    return H.transpose() * noise_information_ * H;
  }

  /// Measurement noise covariance R.
  Eigen::Matrix2d noiseCovariance() const;
  /// R^-1, precomputed.
  const Eigen::Matrix2d& noiseInformation() const { return noise_information_; }

  /// Ray of a measurement in the world frame (unit vector) for initialising a new target.
  Eigen::Vector3d rayDirection(const UavPose& pose, const Eigen::Vector2d& measurement) const;

 private:
  CameraParameters parameters_;
  Eigen::Matrix2d noise_information_;
  double cos2_half_field_of_view_;
};

/// One noisy camera measurement (eq. 5) made at `step`.
struct CameraObservation {
  int step = 0;     ///< The step k of the measurement.
  RobotId robot;    ///< The UAV whose camera measured.
  TargetId target;  ///< The target measured (known data association).
  Eigen::Vector2d measurement = Eigen::Vector2d::Zero();  ///< (bearing, elevation) [rad].
};

}  // namespace igmpc
