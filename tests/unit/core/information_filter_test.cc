// SPDX-License-Identifier: Apache-2.0
#include "igmpc/estimation/information_filter.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>
#include <vector>

#include "igmpc/core/angles.h"
#include "igmpc/core/error.h"
#include "random_matrices.h"

namespace igmpc {
namespace {

UavPose uavAt(double x, double y, double altitude, double heading, double roll) {
  UavPose pose;
  pose.x = x;
  pose.y = y;
  pose.altitude = altitude;
  pose.heading = heading;
  pose.roll = roll;
  return pose;
}

TargetBelief randomTarget(std::mt19937_64& random, int id) {
  std::uniform_real_distribution<double> coordinate(-500.0, 500.0);
  TargetBelief target;
  target.id = TargetId(id);
  target.estimate = Eigen::Vector3d(coordinate(random), coordinate(random), 0.0);
  target.information = testing::randomPositiveDefinite(random, 3, 0.05, 1.0);
  return target;
}

InformationContribution randomContribution(std::mt19937_64& random, int robot, int target) {
  std::normal_distribution<double> normal(0.0, 1.0);
  InformationContribution contribution;
  contribution.robot = RobotId(robot);
  contribution.target = TargetId(target);
  contribution.information = testing::randomPositiveSemiDefinite(random, 3, 2, 0.1);
  contribution.information_vector = Eigen::Vector3d(normal(random), normal(random), normal(random));
  return contribution;
}

TEST(InformationFilter, FusionOrderDoesNotChangeResult) {
  std::mt19937_64 random(17);
  for (int trial = 0; trial < 50; ++trial) {
    const GeolocationBelief belief({randomTarget(random, 1), randomTarget(random, 2)});
    // A and B each hold contributions about both targets from different robots.
    const std::vector<InformationContribution> a = {randomContribution(random, 0, 1),
                                                    randomContribution(random, 0, 2)};
    const std::vector<InformationContribution> b = {randomContribution(random, 1, 2),
                                                    randomContribution(random, 1, 1),
                                                    randomContribution(random, 2, 1)};
    std::vector<InformationContribution> both = a;
    both.insert(both.end(), b.begin(), b.end());
    std::vector<InformationContribution> reversed(both.rbegin(), both.rend());

    const GeolocationBelief a_then_b =
        InformationFilter::fuse(InformationFilter::fuse(belief, a), b);
    const GeolocationBelief b_then_a =
        InformationFilter::fuse(InformationFilter::fuse(belief, b), a);
    const GeolocationBelief at_once = InformationFilter::fuse(belief, both);
    const GeolocationBelief at_once_reversed = InformationFilter::fuse(belief, reversed);
    for (int id : {1, 2}) {
      const TargetBelief& reference = at_once.at(TargetId(id));
      for (const GeolocationBelief* other : {&a_then_b, &b_then_a, &at_once_reversed}) {
        const TargetBelief& target = other->at(TargetId(id));
        EXPECT_LE(testing::relativeDifference(target.estimate, reference.estimate), 1e-12);
        EXPECT_LE(testing::relativeDifference(target.information, reference.information), 1e-12);
      }
      // And the fused result is the additive form of eq. 16.
      Eigen::Matrix3d information = belief.at(TargetId(id)).information;
      Eigen::Vector3d information_vector = information * belief.at(TargetId(id)).estimate;
      for (const InformationContribution& c : both) {
        if (c.target != TargetId(id)) continue;
        information += c.information;
        information_vector += c.information_vector;
      }
      EXPECT_LE(testing::relativeDifference(reference.information, information), 1e-12);
      EXPECT_LE(testing::relativeDifference(reference.estimate,
                                            information.ldlt().solve(information_vector)),
                1e-12);
    }
  }
}

TEST(InformationFilter, FusionOrderOfCameraContributionsFromSeveralUavsDoesNotMatter) {
  const BearingElevationCamera camera(CameraParameters{});
  const Eigen::Vector3d truth(10.0, 20.0, 0.0);
  const std::vector<UavPose> poses = {uavAt(0.0, 0.0, 300.0, 0.3, 0.05),
                                      uavAt(40.0, 60.0, 350.0, -2.0, -0.1),
                                      uavAt(-20.0, 30.0, 400.0, 1.5, 0.0)};
  TargetBelief prior;
  prior.id = TargetId(7);
  prior.estimate = truth + Eigen::Vector3d(4.0, -3.0, 1.0);
  prior.information = Eigen::Vector3d(0.02, 0.03, 0.01).asDiagonal();
  const GeolocationBelief belief({prior});
  std::vector<InformationContribution> contributions;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    ASSERT_TRUE(camera.visible(poses[i], truth));
    const Eigen::Vector2d z = camera.observe(poses[i], truth) + Eigen::Vector2d(0.01, -0.02);
    contributions.push_back(InformationFilter::contribution(camera, RobotId(static_cast<int>(i)), 3,
                                                            poses[i], prior, z));
  }
  GeolocationBelief sequential = belief;
  for (const InformationContribution& c : contributions) {
    sequential = InformationFilter::fuse(sequential, std::span(&c, 1));
  }
  GeolocationBelief reverse_sequential = belief;
  for (auto it = contributions.rbegin(); it != contributions.rend(); ++it) {
    reverse_sequential = InformationFilter::fuse(reverse_sequential, std::span(&*it, 1));
  }
  const GeolocationBelief at_once = InformationFilter::fuse(belief, contributions);
  for (const GeolocationBelief* other : {&sequential, &reverse_sequential}) {
    EXPECT_LE(testing::relativeDifference(other->at(TargetId(7)).estimate,
                                          at_once.at(TargetId(7)).estimate),
              1e-12);
    EXPECT_LE(testing::relativeDifference(other->at(TargetId(7)).information,
                                          at_once.at(TargetId(7)).information),
              1e-12);
  }
}

TEST(InformationFilter, FusedStepEqualsEquation16WhenContributionsShareTheLinearisationPoint) {
  // x+ = x + I+^-1 sum H^T R^-1 mu (eq. 16), with H and mu at the prior estimate.
  const BearingElevationCamera camera(CameraParameters{});
  const Eigen::Vector3d truth(-30.0, 5.0, 0.0);
  TargetBelief prior;
  prior.id = TargetId(1);
  prior.estimate = truth + Eigen::Vector3d(-5.0, 2.0, 3.0);
  prior.information = Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal();
  const std::vector<UavPose> poses = {uavAt(-20.0, 0.0, 300.0, 0.0, 0.0),
                                      uavAt(-40.0, 10.0, 320.0, 2.0, 0.1)};
  std::vector<InformationContribution> contributions;
  Eigen::Matrix3d information = prior.information;
  Eigen::Vector3d gain = Eigen::Vector3d::Zero();
  for (const UavPose& pose : poses) {
    const Eigen::Vector2d z = camera.observe(pose, truth) + Eigen::Vector2d(0.005, 0.01);
    contributions.push_back(InformationFilter::contribution(camera, RobotId(0), 1, pose, prior, z));
    Eigen::Matrix<double, 2, 3> H;
    const Eigen::Vector2d mu = z - camera.observe(pose, prior.estimate, &H);
    information += H.transpose() * camera.noiseInformation() * H;
    gain += H.transpose() * camera.noiseInformation() * mu;
  }
  const TargetBelief fused =
      InformationFilter::fuse(GeolocationBelief({prior}), contributions).at(TargetId(1));
  EXPECT_LE(testing::relativeDifference(fused.information, information), 1e-12);
  EXPECT_LE(
      testing::relativeDifference(fused.estimate, prior.estimate + information.ldlt().solve(gain)),
      1e-12);
}

TEST(InformationFilter, EveryEigenvalueOfTheInformationNeverDecreases) {
  const BearingElevationCamera camera(CameraParameters{});
  std::mt19937_64 random(23);
  std::normal_distribution<double> noise(0.0, camera.parameters().bearing_stddev);
  std::uniform_real_distribution<double> offset(-60.0, 60.0);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> roll(-0.2, 0.2);
  const Eigen::Vector3d truth(0.0, 0.0, 0.0);
  const UavPose first = uavAt(10.0, -15.0, 300.0, 0.4, 0.0);
  const Eigen::Vector2d first_z = camera.observe(first, truth);
  GeolocationBelief belief(
      {InformationFilter::initialise(camera, TargetId(0), first, first_z, {})});
  Eigen::Vector3d previous_eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(belief.at(TargetId(0)).information)
          .eigenvalues();
  Eigen::Matrix3d previous_information = belief.at(TargetId(0)).information;
  int fused_steps = 0;
  for (int step = 1; step <= 60; ++step) {
    std::vector<InformationContribution> contributions;
    for (int robot = 0; robot < 2; ++robot) {
      const UavPose pose =
          uavAt(offset(random), offset(random), 300.0 + 50.0 * robot, angle(random), roll(random));
      if (!camera.visible(pose, truth)) continue;
      const Eigen::Vector2d z =
          camera.observe(pose, truth) + Eigen::Vector2d(noise(random), noise(random));
      contributions.push_back(InformationFilter::contribution(camera, RobotId(robot), step, pose,
                                                              belief.at(TargetId(0)), z));
    }
    belief = InformationFilter::fuse(belief, contributions);
    if (!contributions.empty()) ++fused_steps;
    const Eigen::Matrix3d& information = belief.at(TargetId(0)).information;
    const Eigen::Vector3d eigenvalues =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(information).eigenvalues();
    const double tolerance = 1e-12 * eigenvalues.maxCoeff();
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(eigenvalues(i), previous_eigenvalues(i) - tolerance) << "step " << step;
    }
    // The increment itself is positive semi-definite (H^T R^-1 H).
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(information - previous_information)
                  .eigenvalues()
                  .minCoeff(),
              -tolerance);
    previous_eigenvalues = eigenvalues;
    previous_information = information;
  }
  EXPECT_GT(fused_steps, 20);
  EXPECT_GT(previous_eigenvalues.minCoeff(), 0.0);
}

TEST(InformationFilter, NoiselessObservationAtTheTrueTargetLeavesTheEstimateUnchanged) {
  const BearingElevationCamera camera(CameraParameters{});
  TargetBelief target;
  target.id = TargetId(4);
  target.estimate = Eigen::Vector3d(100.0, -50.0, 2.0);
  target.information = Eigen::Vector3d(0.01, 0.02, 0.005).asDiagonal();
  const UavPose pose = uavAt(120.0, -40.0, 300.0, 1.0, 0.1);
  ASSERT_TRUE(camera.visible(pose, target.estimate));
  const InformationContribution contribution = InformationFilter::contribution(
      camera, RobotId(2), 9, pose, target, camera.observe(pose, target.estimate));
  EXPECT_EQ(contribution.robot, RobotId(2));
  EXPECT_EQ(contribution.target, TargetId(4));
  EXPECT_EQ(contribution.step, 9);
  EXPECT_TRUE(contribution.information.isApprox(
      InformationFilter::predictedInformation(camera, pose, target.estimate), 1e-14));
  const TargetBelief fused =
      InformationFilter::fuse(GeolocationBelief({target}), std::span(&contribution, 1))
          .at(TargetId(4));
  EXPECT_LE((fused.estimate - target.estimate).norm(), 1e-9);
  EXPECT_GT(fused.information.trace(), target.information.trace());
}

TEST(InformationFilter, FusingOneTargetLeavesTheOthersUntouched) {
  std::mt19937_64 random(29);
  const GeolocationBelief belief({randomTarget(random, 1), randomTarget(random, 2)});
  const InformationContribution contribution = randomContribution(random, 0, 2);
  const GeolocationBelief fused = InformationFilter::fuse(belief, std::span(&contribution, 1));
  EXPECT_EQ(fused.at(TargetId(1)).estimate, belief.at(TargetId(1)).estimate);
  EXPECT_EQ(fused.at(TargetId(1)).information, belief.at(TargetId(1)).information);
  EXPECT_NE(fused.at(TargetId(2)).estimate, belief.at(TargetId(2)).estimate);
  EXPECT_FALSE(fused.at(TargetId(2)).information.isApprox(belief.at(TargetId(2)).information));
}

TEST(InformationFilter, FuseOfAnUnknownTargetThrows) {
  std::mt19937_64 random(31);
  const GeolocationBelief belief({randomTarget(random, 1)});
  const InformationContribution unknown = randomContribution(random, 0, 5);
  EXPECT_THROW(InformationFilter::fuse(belief, std::span(&unknown, 1)), InvalidArgument);
}

TEST(InformationFilter, InitialisePutsTheTargetOnTheGroundPlaneAlongTheRay) {
  const BearingElevationCamera camera(CameraParameters{});
  TargetInitialisation settings;
  settings.ground_height = 5.0;
  settings.ground_height_stddev = 8.0;
  const UavPose pose = uavAt(0.0, 0.0, 300.0, 0.8, 0.15);
  const Eigen::Vector3d truth(20.0, -30.0, 5.0);
  ASSERT_TRUE(camera.visible(pose, truth));

  // Noiseless: the ray through the true target meets the ground plane at the target.
  const TargetBelief exact = InformationFilter::initialise(camera, TargetId(3), pose,
                                                           camera.observe(pose, truth), settings);
  EXPECT_EQ(exact.id, TargetId(3));
  EXPECT_LE((exact.estimate - truth).norm(), 1e-9);

  // Noisy: still on the plane, still on the measured ray.
  const Eigen::Vector2d z = camera.observe(pose, truth) + Eigen::Vector2d(0.02, -0.015);
  const TargetBelief target = InformationFilter::initialise(camera, TargetId(3), pose, z, settings);
  EXPECT_NEAR(target.estimate.z(), 5.0, 1e-9);
  const Eigen::Vector3d ray = camera.rayDirection(pose, z);
  const Eigen::Vector3d from_uav = target.estimate - pose.position();
  EXPECT_LE(from_uav.cross(ray).norm(), 1e-9 * from_uav.norm());
  EXPECT_GT(from_uav.dot(ray), 0.0);

  // Information: H^T R^-1 H at the estimate (eq. 16 on a zero prior) + the documented priors,
  // and positive definite.
  Eigen::Matrix3d expected =
      InformationFilter::predictedInformation(camera, pose, target.estimate) +
      settings.regulariser * Eigen::Matrix3d::Identity();
  expected(2, 2) += 1.0 / (8.0 * 8.0);
  EXPECT_TRUE(target.information.isApprox(expected, 1e-12));
  EXPECT_EQ(Eigen::LLT<Eigen::Matrix3d>(target.information).info(), Eigen::Success);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(target.information).eigenvalues()(0),
            0.0);
  // The measurement itself says nothing along the ray: only the priors do.
  const Eigen::Matrix3d measurement_only =
      InformationFilter::predictedInformation(camera, pose, target.estimate);
  EXPECT_LE((measurement_only * ray).norm(), 1e-9 * measurement_only.norm());
}

TEST(InformationFilter, InitialiseThrowsWhenTheRayMissesTheGround) {
  const BearingElevationCamera camera(CameraParameters{});
  const UavPose pose = uavAt(0.0, 0.0, 300.0, 0.0, 0.0);
  // Bearing pi points the optical axis backwards, i.e. straight up for a level UAV.
  EXPECT_THROW(
      InformationFilter::initialise(camera, TargetId(0), pose, Eigen::Vector2d(kPi, 0.0), {}),
      InvalidArgument);
  TargetInitialisation above_the_uav;
  above_the_uav.ground_height = 400.0;
  EXPECT_THROW(InformationFilter::initialise(camera, TargetId(0), pose, Eigen::Vector2d::Zero(),
                                             above_the_uav),
               InvalidArgument);
}

}  // namespace
}  // namespace igmpc
