// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <vector>

namespace igmpc::viewer {

/// The 95% confidence ellipse of a 2D Gaussian, as a view draws it.
struct ConfidenceEllipse {
  double semi_major = 0.0;   ///< [m].
  double semi_minor = 0.0;   ///< [m].
  double orientation = 0.0;  ///< Of the major axis, counter-clockwise from +x (east) [rad].
};

/// The 95% ellipse of the horizontal (x, y) covariance `covariance` [m^2]: semi-axes
/// kConfidence95Scale2d * sqrt(eigenvalue), the same scale the no-go zones use (no_go_zone.h).
/// Negative eigenvalues (round-off) count as 0.
ConfidenceEllipse confidenceEllipse95(const Eigen::Matrix2d& covariance);

/// `count` points of `ellipse` around `centre` [m], evenly spaced in the ellipse's parameter,
/// counter-clockwise from the end of its major axis (point 0) through the end of its minor axis
/// (point count / 4 when count is a multiple of 4); the curve closes from the last to point 0.
std::vector<Eigen::Vector2d> ellipsePoints(const ConfidenceEllipse& ellipse,
                                           const Eigen::Vector2d& centre, int count);

}  // namespace igmpc::viewer
