// SPDX-License-Identifier: Apache-2.0
#include "igmpc/viewer/confidence_ellipse.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "igmpc/constraints/no_go_zone.h"
#include "igmpc/core/angles.h"

namespace igmpc::viewer {

ConfidenceEllipse confidenceEllipse95(const Eigen::Matrix2d& covariance) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(
      0.5 * (covariance + covariance.transpose()));
  const Eigen::Vector2d values = solver.eigenvalues();  // ascending
  const Eigen::Vector2d major_axis = solver.eigenvectors().col(1);
  ConfidenceEllipse ellipse;
  ellipse.semi_major = kConfidence95Scale2d * std::sqrt(std::max(values(1), 0.0));
  ellipse.semi_minor = kConfidence95Scale2d * std::sqrt(std::max(values(0), 0.0));
  ellipse.orientation = std::atan2(major_axis.y(), major_axis.x());
  return ellipse;
}

std::vector<Eigen::Vector2d> ellipsePoints(const ConfidenceEllipse& ellipse,
                                           const Eigen::Vector2d& centre, int count) {
  const Eigen::Vector2d major(std::cos(ellipse.orientation), std::sin(ellipse.orientation));
  const Eigen::Vector2d minor(-major.y(), major.x());
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < count; ++i) {
    const double t = 2.0 * kPi * i / count;
    points.push_back(centre + ellipse.semi_major * std::cos(t) * major +
                     ellipse.semi_minor * std::sin(t) * minor);
  }
  return points;
}

}  // namespace igmpc::viewer
