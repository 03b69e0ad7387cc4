// SPDX-License-Identifier: Apache-2.0
#include "igmpc/sensors/range_bearing_sensor.h"

#include <cmath>

#include "igmpc/core/angles.h"
#include "igmpc/core/error.h"

namespace igmpc {

RangeBearingSensor::RangeBearingSensor(const RangeBearingParameters& parameters)
    : parameters_(parameters) {
  if (!(parameters.max_range > 0.0)) throw InvalidArgument("RangeBearingSensor: max_range > 0");
  if (!(parameters.half_field_of_view > 0.0)) {
    throw InvalidArgument("RangeBearingSensor: half_field_of_view must be > 0");
  }
  if (!(parameters.range_stddev > 0.0 && parameters.bearing_stddev > 0.0)) {
    throw InvalidArgument("RangeBearingSensor: noise standard deviations must be > 0");
  }
}

Eigen::Vector2d RangeBearingSensor::observe(const PlanarPose& pose, const Eigen::Vector2d& feature,
                                            Eigen::Matrix<double, 2, 3>* J_pose,
                                            Eigen::Matrix2d* J_feature) const {
  const double dx = feature(0) - pose(0);
  const double dy = feature(1) - pose(1);
  const double range2 = dx * dx + dy * dy;
  const double range = std::sqrt(range2);
  if (J_feature != nullptr || J_pose != nullptr) {
    Eigen::Matrix2d d_feature;
    d_feature << dx / range, dy / range,  //
        -dy / range2, dx / range2;
    if (J_feature != nullptr) *J_feature = d_feature;
    if (J_pose != nullptr) {
      J_pose->leftCols<2>() = -d_feature;
      J_pose->col(2) << 0.0, -1.0;
    }
  }
  return {range, wrapAngle(std::atan2(dy, dx) - pose(2))};
}

Eigen::Vector2d RangeBearingSensor::inverse(const PlanarPose& pose,
                                            const Eigen::Vector2d& measurement,
                                            Eigen::Matrix<double, 2, 3>* J_pose,
                                            Eigen::Matrix2d* J_measurement) const {
  const double angle = pose(2) + measurement(1);
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const double range = measurement(0);
  if (J_pose != nullptr) {
    *J_pose << 1.0, 0.0, -range * s,  //
        0.0, 1.0, range * c;
  }
  if (J_measurement != nullptr) {
    *J_measurement << c, -range * s,  //
        s, range * c;
  }
  return {pose(0) + range * c, pose(1) + range * s};
}

bool RangeBearingSensor::visible(const PlanarPose& pose, const Eigen::Vector2d& feature) const {
  const Eigen::Vector2d delta = feature - pose.head<2>();
  const double range = delta.norm();
  if (range > parameters_.max_range || range < 1e-6) return false;
  if (parameters_.half_field_of_view >= kPi) return true;
  const double bearing = wrapAngle(std::atan2(delta(1), delta(0)) - pose(2));
  return std::abs(bearing) <= parameters_.half_field_of_view;
}

Eigen::Matrix2d RangeBearingSensor::noiseCovariance() const {
  return Eigen::Vector2d(parameters_.range_stddev * parameters_.range_stddev,
                         parameters_.bearing_stddev * parameters_.bearing_stddev)
      .asDiagonal();
}

}  // namespace igmpc
