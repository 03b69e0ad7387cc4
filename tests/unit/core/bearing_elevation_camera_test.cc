// SPDX-License-Identifier: Apache-2.0
#include "igmpc/sensors/bearing_elevation_camera.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cmath>
#include <random>
#include <vector>

#include "igmpc/core/angles.h"
#include "igmpc/core/error.h"

namespace igmpc {
namespace {

UavPose levelPose(double heading) {
  UavPose pose;
  pose.x = 50.0;
  pose.y = -20.0;
  pose.altitude = 400.0;
  pose.heading = heading;
  pose.roll = 0.0;
  return pose;
}

/// The ground point at horizontal offset `offset` [m] from below the UAV.
Eigen::Vector3d groundPoint(const UavPose& pose, const Eigen::Vector2d& offset) {
  return {pose.x + offset.x(), pose.y + offset.y(), 0.0};
}

Eigen::Vector2d rightOfTrack(double heading) { return {std::sin(heading), -std::cos(heading)}; }
Eigen::Vector2d leftOfTrack(double heading) { return {-std::sin(heading), std::cos(heading)}; }
Eigen::Vector2d alongTrack(double heading) { return {std::cos(heading), std::sin(heading)}; }

TEST(BearingElevationCamera, TargetStraightBelowALevelUavIsVisibleAtZeroBearingAndElevation) {
  const BearingElevationCamera camera(CameraParameters{});
  for (double heading : {-2.0, 0.0, 0.9, kPi}) {
    const UavPose pose = levelPose(heading);
    const Eigen::Vector3d target = groundPoint(pose, Eigen::Vector2d::Zero());
    EXPECT_TRUE(camera.visible(pose, target));
    const Eigen::Vector2d z = camera.observe(pose, target);
    EXPECT_NEAR(z(0), 0.0, 1e-12);
    EXPECT_NEAR(z(1), 0.0, 1e-12);
  }
}

TEST(BearingElevationCamera, VisibilityBoundaryIsExactlyTheHalfFieldOfView) {
  const BearingElevationCamera camera(CameraParameters{});
  const double half = camera.parameters().half_field_of_view;
  const double heading = 0.6;
  const UavPose pose = levelPose(heading);
  const std::vector<Eigen::Vector2d> directions = {
      alongTrack(heading), -alongTrack(heading), leftOfTrack(heading), rightOfTrack(heading),
      (alongTrack(heading) + leftOfTrack(heading)).normalized()};
  for (const Eigen::Vector2d& direction : directions) {
    const Eigen::Vector3d inside =
        groundPoint(pose, pose.altitude * std::tan(half - 1e-6) * direction);
    const Eigen::Vector3d outside =
        groundPoint(pose, pose.altitude * std::tan(half + 1e-6) * direction);
    EXPECT_TRUE(camera.visible(pose, inside)) << direction.transpose();
    EXPECT_FALSE(camera.visible(pose, outside)) << direction.transpose();
  }
}

TEST(BearingElevationCamera, TargetsAboveTheUavAreNeverVisible) {
  const BearingElevationCamera camera(CameraParameters{});
  const UavPose pose = levelPose(0.0);
  EXPECT_FALSE(camera.visible(pose, pose.position() + Eigen::Vector3d(0.0, 0.0, 100.0)));
  EXPECT_FALSE(camera.visible(pose, pose.position()));
}

TEST(BearingElevationCamera, PositiveRollMovesTheViewToTheRightOfTrack) {
  // Left wing down (positive roll) turns the belly, and so the camera, towards the right.
  const BearingElevationCamera camera(CameraParameters{});
  const double roll = 0.4;  // beyond the half field of view, so the nadir leaves the view
  for (double heading : {0.0, 1.2, -2.5}) {
    UavPose pose = levelPose(heading);
    pose.roll = roll;
    const Eigen::Vector3d axis = cameraAxes(pose.heading, pose.roll).row(0).transpose();
    EXPECT_LT(axis.head<2>().dot(leftOfTrack(heading)), 0.0);
    EXPECT_NEAR(axis.head<2>().dot(alongTrack(heading)), 0.0, 1e-15);

    const Eigen::Vector3d centre_of_view =
        groundPoint(pose, pose.altitude * std::tan(roll) * rightOfTrack(heading));
    EXPECT_TRUE(camera.visible(pose, centre_of_view));
    const Eigen::Vector2d z = camera.observe(pose, centre_of_view);
    EXPECT_NEAR(z(0), 0.0, 1e-12);
    EXPECT_NEAR(z(1), 0.0, 1e-12);

    EXPECT_FALSE(camera.visible(pose, groundPoint(pose, Eigen::Vector2d::Zero())));
    EXPECT_FALSE(camera.visible(
        pose, groundPoint(pose, pose.altitude * std::tan(roll) * leftOfTrack(heading))));

    pose.roll = -roll;
    EXPECT_TRUE(camera.visible(
        pose, groundPoint(pose, pose.altitude * std::tan(roll) * leftOfTrack(heading))));
  }
}

TEST(BearingElevationCamera, BearingIsPositiveTowardsTheLeftWingAndElevationTowardsTheNose) {
  const BearingElevationCamera camera(CameraParameters{});
  const double heading = -0.8;
  const UavPose pose = levelPose(heading);
  const Eigen::Vector2d to_left =
      camera.observe(pose, groundPoint(pose, 50.0 * leftOfTrack(heading)));
  EXPECT_NEAR(to_left(0), std::atan2(50.0, pose.altitude), 1e-12);
  EXPECT_NEAR(to_left(1), 0.0, 1e-12);
  const Eigen::Vector2d ahead = camera.observe(pose, groundPoint(pose, 50.0 * alongTrack(heading)));
  EXPECT_NEAR(ahead(0), 0.0, 1e-12);
  EXPECT_NEAR(ahead(1), std::atan2(50.0, pose.altitude), 1e-12);
  // A rolled UAV sees the point below it at bearing = roll (it lies towards the raised left wing
  // from the optical axis's point of view).
  UavPose rolled = pose;
  rolled.roll = 0.2;
  EXPECT_NEAR(camera.observe(rolled, groundPoint(rolled, Eigen::Vector2d::Zero()))(0), 0.2, 1e-12);
}

TEST(BearingElevationCamera, SensorAxesAreARightHandedOrthonormalFrame) {
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int sample = 0; sample < 100; ++sample) {
    const Eigen::Matrix3d axes = cameraAxes(angle(random), 0.5 * angle(random));
    EXPECT_TRUE((axes * axes.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
    EXPECT_NEAR(axes.determinant(), 1.0, 1e-12);
    // x_s (down) cross y_s (left) = z_s (forward); forward stays horizontal at zero pitch.
    EXPECT_TRUE(axes.row(0).cross(axes.row(1)).isApprox(axes.row(2), 1e-12));
    EXPECT_NEAR(axes(2, 2), 0.0, 1e-15);
  }
}

TEST(BearingElevationCamera, RayDirectionInvertsObserve) {
  const BearingElevationCamera camera(CameraParameters{});
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int visible = 0;
  for (int sample = 0; sample < 500; ++sample) {
    UavPose pose = levelPose(kPi * (2.0 * unit(random) - 1.0));
    pose.roll = 0.5 * (2.0 * unit(random) - 1.0);
    const Eigen::Vector3d target(pose.x + 400.0 * (2.0 * unit(random) - 1.0),
                                 pose.y + 400.0 * (2.0 * unit(random) - 1.0), 50.0 * unit(random));
    if (!camera.visible(pose, target)) continue;
    ++visible;
    const Eigen::Vector3d ray = camera.rayDirection(pose, camera.observe(pose, target));
    EXPECT_NEAR(ray.norm(), 1.0, 1e-12);
    EXPECT_TRUE(ray.isApprox((target - pose.position()).normalized(), 1e-12));
  }
  EXPECT_GT(visible, 20);
}

TEST(BearingElevationCamera, NoiseCovarianceIsDiagonalWithTheConfiguredVariances) {
  CameraParameters parameters;
  parameters.bearing_stddev = 0.01;
  parameters.elevation_stddev = 0.03;
  const BearingElevationCamera camera(parameters);
  const Eigen::Matrix2d R = camera.noiseCovariance();
  EXPECT_DOUBLE_EQ(R(0, 0), 1e-4);
  EXPECT_DOUBLE_EQ(R(1, 1), 9e-4);
  EXPECT_DOUBLE_EQ(R(0, 1), 0.0);
  EXPECT_TRUE((camera.noiseInformation() * R).isApprox(Eigen::Matrix2d::Identity(), 1e-12));
}

TEST(BearingElevationCamera, RejectsInvalidParameters) {
  CameraParameters wide;
  wide.half_field_of_view = kPi / 2.0;
  EXPECT_THROW(BearingElevationCamera{wide}, InvalidArgument);
  CameraParameters noiseless;
  noiseless.bearing_stddev = 0.0;
  EXPECT_THROW(BearingElevationCamera{noiseless}, InvalidArgument);
}

}  // namespace
}  // namespace igmpc
