// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/uncertainty_ellipse.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>

#include "igmpc/core/error.h"

namespace igmpc::report {

UncertaintyEllipse UncertaintyEllipse::fromCovariance(const Eigen::Vector2d& centre,
                                                      const Eigen::Matrix2d& covariance,
                                                      double scale) {
  const double asymmetry = std::abs(covariance(0, 1) - covariance(1, 0));
  const double size = covariance.cwiseAbs().maxCoeff();
  if (!covariance.allFinite() || !centre.allFinite() || asymmetry > 1e-9 * std::max(size, 1e-300)) {
    throw InvalidArgument(
        "UncertaintyEllipse::fromCovariance: expected a finite symmetric 2 x 2 "
        "covariance and a finite centre");
  }
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    throw InvalidArgument("UncertaintyEllipse::fromCovariance: scale must be positive and finite");
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
  const Eigen::Vector2d values = solver.eigenvalues();  // Ascending.
  if (values(0) < -1e-12 * std::max(std::abs(values(1)), 1e-300)) {
    throw InvalidArgument(
        "UncertaintyEllipse::fromCovariance: covariance must be positive "
        "semi-definite; smallest eigenvalue is " +
        std::to_string(values(0)));
  }
  UncertaintyEllipse ellipse;
  ellipse.centre = centre;
  ellipse.semi_major = scale * std::sqrt(std::max(values(1), 0.0));
  ellipse.semi_minor = scale * std::sqrt(std::max(values(0), 0.0));
  const Eigen::Vector2d major = solver.eigenvectors().col(1);
  double angle = std::atan2(major.y(), major.x());
  if (angle <= -std::numbers::pi / 2) angle += std::numbers::pi;
  if (angle > std::numbers::pi / 2) angle -= std::numbers::pi;
  ellipse.angle = angle;
  return ellipse;
}

Eigen::Vector2d UncertaintyEllipse::halfExtent() const {
  const double c = std::cos(angle), s = std::sin(angle);
  return {std::hypot(semi_major * c, semi_minor * s), std::hypot(semi_major * s, semi_minor * c)};
}

}  // namespace igmpc::report
