// SPDX-License-Identifier: Apache-2.0
#include "igmpc/sensors/range_bearing_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "igmpc/core/angles.h"
#include "igmpc/core/error.h"

namespace igmpc {
namespace {

TEST(RangeBearingSensor, MeasuresRangeAndBearingRelativeToTheHeading) {
  const RangeBearingSensor sensor(RangeBearingParameters{});
  const PlanarPose pose(1.0, 2.0, kPi / 2.0);  // facing +y
  const Eigen::Vector2d ahead = sensor.observe(pose, Eigen::Vector2d(1.0, 5.0));
  EXPECT_NEAR(ahead(0), 3.0, 1e-12);
  EXPECT_NEAR(ahead(1), 0.0, 1e-12);
  const Eigen::Vector2d left = sensor.observe(pose, Eigen::Vector2d(-1.0, 2.0));
  EXPECT_NEAR(left(0), 2.0, 1e-12);
  EXPECT_NEAR(left(1), kPi / 2.0, 1e-12);
  // Behind: bearing wrapped to (-pi, pi].
  const Eigen::Vector2d behind = sensor.observe(pose, Eigen::Vector2d(1.0 + 1e-9, 0.0));
  EXPECT_NEAR(std::abs(behind(1)), kPi, 1e-6);
  EXPECT_LE(behind(1), kPi);
  EXPECT_GT(behind(1), -kPi);
}

TEST(RangeBearingSensor, InverseObservationRecoversTheFeature) {
  const RangeBearingSensor sensor(RangeBearingParameters{});
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int sample = 0; sample < 200; ++sample) {
    const PlanarPose pose(coordinate(random), coordinate(random), angle(random));
    const Eigen::Vector2d feature(coordinate(random), coordinate(random));
    if ((feature - pose.head<2>()).norm() < 1e-3) continue;
    const Eigen::Vector2d recovered = sensor.inverse(pose, sensor.observe(pose, feature));
    EXPECT_TRUE(recovered.isApprox(feature, 1e-12)) << recovered.transpose();
  }
}

TEST(RangeBearingSensor, VisibleOnlyWithinRangeAndFieldOfView) {
  RangeBearingParameters parameters;
  parameters.max_range = 5.0;
  parameters.half_field_of_view = degreesToRadians(22.5);
  const RangeBearingSensor sensor(parameters);
  const PlanarPose pose(0.0, 0.0, 0.0);
  const double half = parameters.half_field_of_view;
  EXPECT_TRUE(sensor.visible(pose, Eigen::Vector2d(4.99, 0.0)));
  EXPECT_FALSE(sensor.visible(pose, Eigen::Vector2d(5.01, 0.0)));
  EXPECT_TRUE(
      sensor.visible(pose, 3.0 * Eigen::Vector2d(std::cos(half - 1e-6), std::sin(half - 1e-6))));
  EXPECT_FALSE(
      sensor.visible(pose, 3.0 * Eigen::Vector2d(std::cos(half + 1e-6), std::sin(half + 1e-6))));
  EXPECT_FALSE(
      sensor.visible(pose, 3.0 * Eigen::Vector2d(std::cos(-half - 1e-6), std::sin(-half - 1e-6))));
  EXPECT_FALSE(sensor.visible(pose, Eigen::Vector2d(-3.0, 0.0)));
}

TEST(RangeBearingSensor, InfiniteRangeAndFullFieldOfViewRemoveTheLimits) {
  RangeBearingParameters parameters;
  parameters.max_range = std::numeric_limits<double>::infinity();
  parameters.half_field_of_view = kPi;
  const RangeBearingSensor sensor(parameters);
  const PlanarPose pose(0.0, 0.0, 0.3);
  EXPECT_TRUE(sensor.visible(pose, Eigen::Vector2d(-1000.0, 3.0)));
  EXPECT_TRUE(sensor.visible(pose, Eigen::Vector2d(0.0, -1e6)));
}

TEST(RangeBearingSensor, NoiseCovarianceIsDiagonalRangeThenBearing) {
  RangeBearingParameters parameters;
  parameters.range_stddev = 0.5;
  parameters.bearing_stddev = 0.02;
  const Eigen::Matrix2d R = RangeBearingSensor(parameters).noiseCovariance();
  EXPECT_DOUBLE_EQ(R(0, 0), 0.25);
  EXPECT_DOUBLE_EQ(R(1, 1), 4e-4);
  EXPECT_DOUBLE_EQ(R(0, 1), 0.0);
}

TEST(RangeBearingSensor, RejectsInvalidParameters) {
  RangeBearingParameters no_range;
  no_range.max_range = 0.0;
  EXPECT_THROW(RangeBearingSensor{no_range}, InvalidArgument);
  RangeBearingParameters blind;
  blind.half_field_of_view = 0.0;
  EXPECT_THROW(RangeBearingSensor{blind}, InvalidArgument);
  RangeBearingParameters noiseless;
  noiseless.range_stddev = 0.0;
  EXPECT_THROW(RangeBearingSensor{noiseless}, InvalidArgument);
}

}  // namespace
}  // namespace igmpc
