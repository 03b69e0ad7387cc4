// SPDX-License-Identifier: Apache-2.0
#include "igmpc/viewer/confidence_ellipse.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "igmpc/constraints/no_go_zone.h"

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

}  // namespace igmpc::viewer
