// SPDX-License-Identifier: Apache-2.0
#include "igmpc/viewer/confidence_ellipse.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "igmpc/constraints/no_go_zone.h"

namespace igmpc::viewer {
namespace {

TEST(ConfidenceEllipse, AxisAlignedCovarianceGivesScaledStandardDeviations) {
  const ConfidenceEllipse ellipse = confidenceEllipse95(Eigen::Vector2d(25.0, 100.0).asDiagonal());
  EXPECT_NEAR(ellipse.semi_major, kConfidence95Scale2d * 10.0, 1e-12);
  EXPECT_NEAR(ellipse.semi_minor, kConfidence95Scale2d * 5.0, 1e-12);
  // The major axis is north (+y), either way round.
  EXPECT_NEAR(std::abs(std::sin(ellipse.orientation)), 1.0, 1e-12);
}

TEST(ConfidenceEllipse, RotatedCovarianceGivesItsMajorAxisDirection) {
  const double angle = std::numbers::pi / 6;
  Eigen::Matrix2d rotation;
  rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  const Eigen::Matrix2d covariance =
      rotation * Eigen::Vector2d(16.0, 1.0).asDiagonal() * rotation.transpose();
  const ConfidenceEllipse ellipse = confidenceEllipse95(covariance);
  EXPECT_NEAR(ellipse.semi_major, kConfidence95Scale2d * 4.0, 1e-9);
  EXPECT_NEAR(ellipse.semi_minor, kConfidence95Scale2d * 1.0, 1e-9);
  // An axis, not a vector: angle and angle + pi are the same ellipse.
  EXPECT_NEAR(std::sin(2 * ellipse.orientation), std::sin(2 * angle), 1e-9);
  EXPECT_NEAR(std::cos(2 * ellipse.orientation), std::cos(2 * angle), 1e-9);
}

TEST(ConfidenceEllipse, MajorSemiAxisIsTheZoneRadiusWithoutSafetyDistance) {
  Eigen::Matrix2d covariance;
  covariance << 30.0, 12.0, 12.0, 20.0;
  const NoGoZone zone = NoGoZone::fromCovariance(TargetId(0), {0, 0}, covariance, 0.0);
  EXPECT_NEAR(confidenceEllipse95(covariance).semi_major, zone.radius, 1e-9);
}

}  // namespace
}  // namespace igmpc::viewer
