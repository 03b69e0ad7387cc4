// SPDX-License-Identifier: Apache-2.0
#include "igmpc/constraints/no_go_zone.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "igmpc/core/angles.h"
#include "igmpc/estimation/information_filter.h"

namespace igmpc {
namespace {

NoGoZone zoneAt(double x, double y, double radius) {
  NoGoZone zone;
  zone.feature = TargetId(1);
  zone.centre = Eigen::Vector2d(x, y);
  zone.radius = radius;
  return zone;
}

TEST(NoGoZone, ConfidenceScaleIsTheSquareRootOfTheChiSquare95Quantile) {
  // For 2 degrees of freedom the chi-square quantile has the closed form -2 ln(1 - p).
  EXPECT_NEAR(kConfidence95Scale2d, std::sqrt(-2.0 * std::log(0.05)), 1e-12);
  EXPECT_NEAR(kConfidence95Scale2d, 2.4477, 1e-4);
}

TEST(NoGoZone, RadiusIsTheMajorSemiAxisOfThe95PercentEllipsePlusTheSafetyDistance) {
  const NoGoZone diagonal = NoGoZone::fromCovariance(TargetId(3), Eigen::Vector2d(1.0, 2.0),
                                                     Eigen::Vector2d(4.0, 1.0).asDiagonal(), 0.5);
  EXPECT_EQ(diagonal.feature, TargetId(3));
  EXPECT_EQ(diagonal.centre, Eigen::Vector2d(1.0, 2.0));
  EXPECT_NEAR(diagonal.radius, 2.0 * kConfidence95Scale2d + 0.5, 1e-12);

  // The same ellipse rotated by 30 degrees: the major axis does not depend on orientation.
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(degreesToRadians(30.0)).toRotationMatrix();
  const Eigen::Matrix2d rotated =
      rotation * Eigen::Vector2d(9.0, 1.0).asDiagonal() * rotation.transpose();
  EXPECT_NEAR(NoGoZone::fromCovariance(TargetId(3), Eigen::Vector2d::Zero(), rotated, 2.0).radius,
              3.0 * kConfidence95Scale2d + 2.0, 1e-12);

  // A perfectly known feature leaves only the safety distance.
  EXPECT_NEAR(
      NoGoZone::fromCovariance(TargetId(3), Eigen::Vector2d::Zero(), Eigen::Matrix2d::Zero(), 1.5)
          .radius,
      1.5, 1e-15);
}

TEST(NoGoZone, ShrinksAsInformationAboutTheTargetGrows) {
  const BearingElevationCamera camera(CameraParameters{});
  const Eigen::Vector3d truth(0.0, 0.0, 0.0);
  UavPose pose;
  pose.altitude = 300.0;
  GeolocationBelief belief(
      {InformationFilter::initialise(camera, TargetId(1), pose, camera.observe(pose, truth), {})});
  std::mt19937_64 random(89);
  std::uniform_real_distribution<double> offset(-70.0, 70.0);
  std::uniform_real_distribution<double> heading(-kPi, kPi);
  double previous = std::numeric_limits<double>::infinity();
  int shrinking_steps = 0;
  for (int step = 0; step < 40; ++step) {
    const TargetBelief& target = belief.at(TargetId(1));
    const NoGoZone zone = NoGoZone::fromCovariance(TargetId(1), target.estimate.head<2>(),
                                                   target.covariance().topLeftCorner<2, 2>(), 10.0);
    EXPECT_LE(zone.radius, previous * (1.0 + 1e-12)) << "step " << step;
    if (zone.radius < previous) ++shrinking_steps;
    EXPECT_GT(zone.radius, 10.0);
    previous = zone.radius;

    pose.x = offset(random);
    pose.y = offset(random);
    pose.heading = heading(random);
    if (!camera.visible(pose, truth)) continue;
    const InformationContribution contribution = InformationFilter::contribution(
        camera, RobotId(0), step, pose, target, camera.observe(pose, truth));
    belief = InformationFilter::fuse(belief, std::span(&contribution, 1));
  }
  EXPECT_GT(shrinking_steps, 10);
}

TEST(NoGoZone, ContainsIsStrictlyInsideTheDisc) {
  const NoGoZone zone = zoneAt(1.0, 1.0, 2.0);
  EXPECT_TRUE(zone.contains(Eigen::Vector2d(1.0, 1.0)));
  EXPECT_TRUE(zone.contains(Eigen::Vector2d(2.9, 1.0)));
  EXPECT_FALSE(zone.contains(Eigen::Vector2d(3.0, 1.0)));
  EXPECT_FALSE(zone.contains(Eigen::Vector2d(3.1, 1.0)));
}

TEST(NoGoZone, SegmentIntersection) {
  const NoGoZone zone = zoneAt(0.0, 0.0, 1.0);
  const auto intersects = [&](double ax, double ay, double bx, double by) {
    return zone.intersectsSegment(Eigen::Vector2d(ax, ay), Eigen::Vector2d(bx, by));
  };
  // Crossing through the middle with both endpoints outside.
  EXPECT_TRUE(intersects(-3.0, 0.2, 3.0, -0.1));
  // Tangent: touching the boundary is not entering; just inside is.
  EXPECT_FALSE(intersects(-3.0, 1.0, 3.0, 1.0));
  EXPECT_TRUE(intersects(-3.0, 1.0 - 1e-9, 3.0, 1.0 - 1e-9));
  // Endpoints inside: one, or both.
  EXPECT_TRUE(intersects(0.5, 0.0, 5.0, 5.0));
  EXPECT_TRUE(intersects(-5.0, 5.0, 0.0, 0.9));
  EXPECT_TRUE(intersects(-0.3, 0.1, 0.4, -0.2));
  // Far away, and on the line through the zone but stopping short of it.
  EXPECT_FALSE(intersects(10.0, 10.0, 20.0, 12.0));
  EXPECT_FALSE(intersects(2.0, 0.0, 5.0, 0.0));
  EXPECT_FALSE(intersects(-5.0, 0.0, -1.0 - 1e-9, 0.0));
  // A degenerate segment is a point.
  EXPECT_TRUE(intersects(0.2, 0.2, 0.2, 0.2));
  EXPECT_FALSE(intersects(2.0, 2.0, 2.0, 2.0));
}

TEST(WorkingArea, ContainsItsBoundaryAndNothingOutside) {
  WorkingArea area;
  area.min_corner = Eigen::Vector2d(-10.0, 0.0);
  area.max_corner = Eigen::Vector2d(10.0, 5.0);
  EXPECT_TRUE(area.contains(Eigen::Vector2d(0.0, 2.0)));
  EXPECT_TRUE(area.contains(Eigen::Vector2d(-10.0, 0.0)));
  EXPECT_TRUE(area.contains(Eigen::Vector2d(10.0, 5.0)));
  EXPECT_FALSE(area.contains(Eigen::Vector2d(10.0 + 1e-9, 2.0)));
  EXPECT_FALSE(area.contains(Eigen::Vector2d(0.0, -1e-9)));
  EXPECT_TRUE(WorkingArea{}.contains(Eigen::Vector2d(1e12, -1e12)));  // default: unbounded
}

SafeRegion testRegion() {
  WorkingArea area;
  area.min_corner = Eigen::Vector2d(0.0, 0.0);
  area.max_corner = Eigen::Vector2d(100.0, 100.0);
  return SafeRegion(area, {zoneAt(50.0, 50.0, 10.0), zoneAt(20.0, 80.0, 5.0)});
}

TEST(SafeRegion, ContainsPointsInTheAreaOutsideEveryZone) {
  const SafeRegion region = testRegion();
  EXPECT_TRUE(region.contains(Eigen::Vector2d(10.0, 10.0)));
  EXPECT_FALSE(region.contains(Eigen::Vector2d(52.0, 48.0)));
  EXPECT_FALSE(region.contains(Eigen::Vector2d(21.0, 81.0)));
  EXPECT_FALSE(region.contains(Eigen::Vector2d(-1.0, 10.0)));
}

TEST(SafeRegion, ContainsPathChecksTheAreaAndEverySegmentAgainstEveryZone) {
  const SafeRegion region = testRegion();
  const std::vector<Eigen::Vector2d> clear = {{10.0, 10.0}, {30.0, 20.0}, {90.0, 30.0}};
  EXPECT_TRUE(region.containsPath(clear));
  // Every vertex is safe, but the middle segment cuts through the zone at (50, 50).
  const std::vector<Eigen::Vector2d> cutting = {{10.0, 10.0}, {35.0, 50.0}, {65.0, 50.0}};
  EXPECT_FALSE(region.containsPath(cutting));
  // Leaves the working area.
  const std::vector<Eigen::Vector2d> leaving = {{10.0, 10.0}, {10.0, -5.0}};
  EXPECT_FALSE(region.containsPath(leaving));
  // Ends inside the second zone.
  const std::vector<Eigen::Vector2d> ending_inside = {{10.0, 70.0}, {19.0, 79.0}};
  EXPECT_FALSE(region.containsPath(ending_inside));
  const std::vector<Eigen::Vector2d> single = {{10.0, 10.0}};
  EXPECT_TRUE(region.containsPath(single));
}

TEST(SafeRegion, APathStartingInsideAZoneIsSafeOnlyIfItKeepsMovingAway) {
  const SafeRegion region = testRegion();
  // The zone grew over the robot: moving out radially is allowed...
  const std::vector<Eigen::Vector2d> escaping = {{52.0, 50.0}, {56.0, 50.0}, {62.0, 50.0}};
  EXPECT_TRUE(region.containsPath(escaping));
  // ...moving deeper is not, nor turning back towards the centre after leaving.
  const std::vector<Eigen::Vector2d> deeper = {{55.0, 50.0}, {52.0, 50.0}};
  EXPECT_FALSE(region.containsPath(deeper));
  const std::vector<Eigen::Vector2d> returning = {{55.0, 50.0}, {65.0, 50.0}, {62.0, 50.0}};
  EXPECT_FALSE(region.containsPath(returning));
  // The escape rule applies to that zone only: the other zone is still checked per segment.
  const std::vector<Eigen::Vector2d> into_other = {{45.0, 55.0}, {20.0, 80.0}};
  EXPECT_FALSE(region.containsPath(into_other));
}

}  // namespace
}  // namespace igmpc
