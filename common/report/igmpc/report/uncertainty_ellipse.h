// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>

#include "igmpc/constraints/no_go_zone.h"

namespace igmpc::report {

/// A confidence ellipse of a 2D Gaussian in world coordinates [m].
struct UncertaintyEllipse {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double semi_major = 0.0;  ///< [m], >= semi_minor.
  double semi_minor = 0.0;  ///< [m].
  /// Angle of the major axis from the world x axis, counter-clockwise, in (-pi/2, pi/2] [rad].
  double angle = 0.0;

  /// The ellipse {p : (p - centre)' covariance^-1 (p - centre) <= scale^2}: semi-axes
  /// scale * sqrt(eigenvalues), major axis along the eigenvector of the larger eigenvalue. The
  /// default scale 2.4477 gives the 95% ellipse (the one no-go zones are built from). Throws
  /// InvalidArgument if `covariance` is not symmetric positive semi-definite or not finite.
  static UncertaintyEllipse fromCovariance(const Eigen::Vector2d& centre,
                                           const Eigen::Matrix2d& covariance,
                                           double scale = kConfidence95Scale2d);

  /// Half-widths of the axis-aligned box that just contains the ellipse [m].
  Eigen::Vector2d halfExtent() const;
};

}  // namespace igmpc::report
