// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "igmpc/core/error.h"
#include "igmpc/report/axis_ticks.h"
#include "igmpc/report/plot_bounds.h"
#include "igmpc/report/target_uncertainty.h"
#include "igmpc/report/uncertainty_ellipse.h"
#include "test_records.h"

namespace igmpc::report {
namespace {

constexpr double kScale = 2.447746830680816;

Eigen::Matrix2d rotatedCovariance(double angle, double major_variance, double minor_variance) {
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(angle).toRotationMatrix();
  return rotation * Eigen::Vector2d(major_variance, minor_variance).asDiagonal() *
         rotation.transpose();
}

TEST(UncertaintyEllipse, AxisAlignedCovarianceGivesScaledStandardDeviations) {
  const UncertaintyEllipse ellipse =
      UncertaintyEllipse::fromCovariance({1.0, 2.0}, Eigen::Vector2d(4.0, 1.0).asDiagonal());
  EXPECT_NEAR(ellipse.semi_major, kScale * 2.0, 1e-12);
  EXPECT_NEAR(ellipse.semi_minor, kScale * 1.0, 1e-12);
  EXPECT_NEAR(ellipse.angle, 0.0, 1e-12);
  EXPECT_EQ(ellipse.centre, Eigen::Vector2d(1.0, 2.0));
}

TEST(UncertaintyEllipse, LargerVarianceAlongYPointsTheMajorAxisUp) {
  const UncertaintyEllipse ellipse =
      UncertaintyEllipse::fromCovariance({0.0, 0.0}, Eigen::Vector2d(1.0, 9.0).asDiagonal());
  EXPECT_NEAR(ellipse.semi_major, kScale * 3.0, 1e-12);
  EXPECT_NEAR(std::abs(ellipse.angle), std::numbers::pi / 2, 1e-12);
}

TEST(UncertaintyEllipse, RotatedCovarianceRecoversAxesAndRotation) {
  for (double degrees : {-75.0, -30.0, 10.0, 30.0, 60.0, 89.0}) {
    const double angle = degrees * std::numbers::pi / 180.0;
    const UncertaintyEllipse ellipse =
        UncertaintyEllipse::fromCovariance({0.0, 0.0}, rotatedCovariance(angle, 9.0, 0.25), 1.0);
    EXPECT_NEAR(ellipse.semi_major, 3.0, 1e-9) << degrees;
    EXPECT_NEAR(ellipse.semi_minor, 0.5, 1e-9) << degrees;
    EXPECT_NEAR(ellipse.angle, angle, 1e-9) << degrees;
  }
}

TEST(UncertaintyEllipse, HalfExtentBoundsTheRotatedEllipse) {
  const UncertaintyEllipse ellipse = UncertaintyEllipse::fromCovariance(
      {0.0, 0.0}, rotatedCovariance(std::numbers::pi / 4, 4.0, 1.0), 1.0);
  // At 45 degrees both half-widths are sqrt((a^2 + b^2) / 2).
  EXPECT_NEAR(ellipse.halfExtent().x(), std::sqrt(2.5), 1e-9);
  EXPECT_NEAR(ellipse.halfExtent().y(), std::sqrt(2.5), 1e-9);
}

TEST(UncertaintyEllipse, RejectsIndefiniteOrAsymmetricCovariance) {
  Eigen::Matrix2d indefinite;
  indefinite << 1.0, 2.0, 2.0, 1.0;
  EXPECT_THROW(UncertaintyEllipse::fromCovariance({0, 0}, indefinite), InvalidArgument);
  Eigen::Matrix2d asymmetric;
  asymmetric << 1.0, 0.5, 0.0, 1.0;
  EXPECT_THROW(UncertaintyEllipse::fromCovariance({0, 0}, asymmetric), InvalidArgument);
}

TEST(TargetUncertainty, GeolocationMarginalIsTheTopLeftOfTheInverseInformation) {
  Eigen::Matrix3d covariance;
  covariance << 16.0, 3.0, 6.0, 3.0, 4.0, -2.0, 6.0, -2.0, 100.0;
  TargetTrack target;
  target.id = TargetId(1);
  target.final_matrix = testing::rowMajor(covariance.inverse());
  const std::optional<Eigen::Matrix2d> horizontal = horizontalCovariance(target, "information");
  ASSERT_TRUE(horizontal.has_value());
  EXPECT_TRUE(horizontal->isApprox(covariance.topLeftCorner<2, 2>(), 1e-9));
  // Not the inverse of the information's own top-left block (that would be the conditional).
  const Eigen::Matrix2d conditional = covariance.inverse().topLeftCorner<2, 2>().inverse();
  EXPECT_FALSE(horizontal->isApprox(conditional, 1e-3));
}

TEST(TargetUncertainty, CovarianceIsUsedAsIsAndBadMatricesAreReported) {
  TargetTrack target;
  target.id = TargetId(2);
  target.final_matrix = {0.04, 0.01, 0.01, 0.09};
  const std::optional<Eigen::Matrix2d> horizontal = horizontalCovariance(target, "covariance");
  ASSERT_TRUE(horizontal.has_value());
  EXPECT_DOUBLE_EQ((*horizontal)(1, 1), 0.09);

  target.final_matrix = {1.0, 0.0, 0.0, 0.0};  // Information with an unobserved direction.
  EXPECT_FALSE(horizontalCovariance(target, "information").has_value());
  target.final_matrix = {1.0, 0.0, 0.0};
  EXPECT_THROW(horizontalCovariance(target, "information"), InvalidArgument);
  target.final_matrix = {1.0, 0.0, 0.0, 1.0};
  EXPECT_THROW(horizontalCovariance(target, "precision"), InvalidArgument);
  target.final_matrix.clear();
  EXPECT_FALSE(horizontalCovariance(target, "information").has_value());
}

TEST(TargetUncertainty, FinalEstimateIsTheLastDetectedOne) {
  TargetTrack target;
  target.estimates = {{}, {1.0, 2.0}, {3.0, 4.0}, {}};
  EXPECT_EQ(finalEstimate(target), (std::vector<double>{3.0, 4.0}));
  target.estimates = {{}, {}};
  EXPECT_FALSE(finalEstimate(target).has_value());
}

TEST(PlotBounds, GrowsWithPointsAndDiscsAndIgnoresNonFinitePoints) {
  PlotBounds bounds;
  EXPECT_TRUE(bounds.empty());
  bounds.include(1.0, 2.0);
  bounds.include(std::nan(""), 100.0);
  bounds.includeDisc(0.0, 0.0, 3.0);
  EXPECT_DOUBLE_EQ(bounds.min_x, -3.0);
  EXPECT_DOUBLE_EQ(bounds.max_y, 3.0);
  const PlotBounds padded = bounds.padded(0.1, 0.0);
  EXPECT_DOUBLE_EQ(padded.min_x, -3.6);
  EXPECT_TRUE(padded.contains(bounds));
}

TEST(EqualAspectView, KeepsOneScaleAndContainsTheBounds) {
  const PlotBounds tall{0.0, 0.0, 10.0, 100.0};
  const EqualAspectView view(tall, 300.0, 600.0, 300.0, 600.0);
  EXPECT_DOUBLE_EQ(view.height(), 600.0);
  EXPECT_DOUBLE_EQ(view.width(), 300.0);  // Widened to the minimum width.
  EXPECT_TRUE(view.visible().contains(tall));
  EXPECT_NEAR(view.visible().width() / view.visible().height(), view.width() / view.height(),
              1e-12);
  EXPECT_DOUBLE_EQ(view.pixelX(view.visible().min_x), 0.0);
  EXPECT_DOUBLE_EQ(view.pixelY(view.visible().min_y), view.height());  // y up in the world.
  EXPECT_THROW(EqualAspectView(PlotBounds{}, 300, 600, 300, 600), InvalidArgument);
}

TEST(AxisTicks, NiceStepsAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(niceTickStep(100.0, 5), 20.0);
  EXPECT_DOUBLE_EQ(niceTickStep(7.0, 6), 2.0);
  EXPECT_DOUBLE_EQ(niceTickStep(0.03, 6), 0.005);
  EXPECT_THROW(niceTickStep(0.0, 5), InvalidArgument);
  const std::vector<double> ticks = linearTicks(-0.25, 1.0, 0.5);
  EXPECT_EQ(ticks, (std::vector<double>{0.0, 0.5, 1.0}));
}

TEST(AxisTicks, LinearAxisRoundsOutToWholeTicks) {
  const LinearAxis axis = LinearAxis::fit(0.7, 9.2);
  EXPECT_LE(axis.low, 0.7);
  EXPECT_GE(axis.high, 9.2);
  EXPECT_DOUBLE_EQ(axis.ticks.front(), axis.low);
  EXPECT_DOUBLE_EQ(axis.ticks.back(), axis.high);
  const LinearAxis flat = LinearAxis::fit(5.0, 5.0);
  EXPECT_LT(flat.low, 5.0);
  EXPECT_GT(flat.high, 5.0);
}

TEST(AxisTicks, LogAxisCoversWholeDecadesWithAtMostEightLabels) {
  const LogAxis axis = LogAxis::fit(0.003, 420.0);
  EXPECT_EQ(axis.low_exponent, -3);
  EXPECT_EQ(axis.high_exponent, 3);
  EXPECT_EQ(axis.tick_exponents.size(), 7u);
  EXPECT_LE(LogAxis::fit(1e-10, 1e10).tick_exponents.size(), 8u);
  EXPECT_THROW(LogAxis::fit(0.0, 1.0), InvalidArgument);
}

}  // namespace
}  // namespace igmpc::report
