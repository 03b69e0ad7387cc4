// SPDX-License-Identifier: Apache-2.0
#include "igmpc/sensors/bearing_elevation_camera.h"

#include <Eigen/LU>

#include "igmpc/core/angles.h"
#include "igmpc/core/error.h"

namespace igmpc {

BearingElevationCamera::BearingElevationCamera(const CameraParameters& parameters)
    : parameters_(parameters) {
  if (!(parameters.half_field_of_view > 0.0 && parameters.half_field_of_view < kPi / 2.0)) {
    throw InvalidArgument("BearingElevationCamera: half_field_of_view must be in (0, pi/2)");
  }
  if (!(parameters.bearing_stddev > 0.0 && parameters.elevation_stddev > 0.0)) {
    throw InvalidArgument("BearingElevationCamera: noise standard deviations must be > 0");
  }
  noise_information_ = noiseCovariance().inverse();
  cos2_half_field_of_view_ =
      std::cos(parameters.half_field_of_view) * std::cos(parameters.half_field_of_view);
}

Eigen::Vector2d BearingElevationCamera::observe(const UavPose& pose, const Eigen::Vector3d& target,
                                                Eigen::Matrix<double, 2, 3>* H) const {
  return bearingElevation<double>(cameraAxes(pose.heading, pose.roll), target - pose.position(), H);
}

bool BearingElevationCamera::visible(const UavPose& pose, const Eigen::Vector3d& target) const {
  return visible(cameraAxes(pose.heading, pose.roll), target - pose.position());
}

Eigen::Matrix2d BearingElevationCamera::noiseCovariance() const {
  return Eigen::Vector2d(parameters_.bearing_stddev * parameters_.bearing_stddev,
                         parameters_.elevation_stddev * parameters_.elevation_stddev)
      .asDiagonal();
}

Eigen::Vector3d BearingElevationCamera::rayDirection(const UavPose& pose,
                                                     const Eigen::Vector2d& measurement) const {
  const double bearing = measurement(0);
  const double elevation = measurement(1);
  const Eigen::Vector3d in_sensor(std::cos(elevation) * std::cos(bearing),
                                  std::cos(elevation) * std::sin(bearing), std::sin(elevation));
  return cameraAxes(pose.heading, pose.roll).transpose() * in_sensor;
}

}  // namespace igmpc
