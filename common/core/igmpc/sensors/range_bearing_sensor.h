// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>

#include "igmpc/core/ids.h"
#include "igmpc/models/unicycle_model.h"

namespace igmpc {

/// Range-bearing sensor of the SPLAM robot (Section 4.1). A limit set to infinity (range) or to
/// pi or more (field of view) is removed, as in Section 4.1.2.
struct RangeBearingParameters {
  double max_range = 5.0;              ///< [m].
  double half_field_of_view = 0.3927;  ///< [rad]; the paper's +-22.5 degrees.
  double range_stddev = 0.5;           ///< [m]; large, so the sensor is close to bearing-only.
  double bearing_stddev = 0.0175;      ///< [rad].
};

/// z = (range, bearing) of a point feature from a planar pose; bearing relative to the heading,
/// wrapped to (-pi, pi].
class RangeBearingSensor {
 public:
  /// Throws InvalidArgument unless max_range, half_field_of_view and both standard deviations
  /// are > 0.
  explicit RangeBearingSensor(const RangeBearingParameters& parameters);

  /// The limits and noise it was built with.
  const RangeBearingParameters& parameters() const { return parameters_; }

  /// h(x_r, x_f) with `J_pose` = dh/dx_r (2x3) and `J_feature` = dh/dx_f (2x2).
  Eigen::Vector2d observe(const PlanarPose& pose, const Eigen::Vector2d& feature,
                          Eigen::Matrix<double, 2, 3>* J_pose = nullptr,
                          Eigen::Matrix2d* J_feature = nullptr) const;

  /// Inverse observation g(x_r, z) = feature position, with `J_pose` = dg/dx_r (2x3) and
  /// `J_measurement` = dg/dz (2x2), for state augmentation.
  Eigen::Vector2d inverse(const PlanarPose& pose, const Eigen::Vector2d& measurement,
                          Eigen::Matrix<double, 2, 3>* J_pose = nullptr,
                          Eigen::Matrix2d* J_measurement = nullptr) const;

  /// True if the feature is within range and field of view (membership of J(k), eq. 3).
  bool visible(const PlanarPose& pose, const Eigen::Vector2d& feature) const;

  /// R = diag(range_stddev^2, bearing_stddev^2) [m^2, rad^2] (eq. 3).
  Eigen::Matrix2d noiseCovariance() const;

 private:
  RangeBearingParameters parameters_;
};

/// A range-bearing measurement of a feature with known data association.
struct RangeBearingObservation {
  TargetId feature;             ///< The feature observed.
  Eigen::Vector2d measurement;  ///< (range [m], bearing [rad]).
};

}  // namespace igmpc
