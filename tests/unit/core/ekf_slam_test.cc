// SPDX-License-Identifier: Apache-2.0
#include "igmpc/estimation/ekf_slam.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <functional>
#include <random>
#include <vector>

#include "igmpc/core/angles.h"
#include "random_matrices.h"

namespace igmpc {
namespace {

EkfSlam makeFilter() {
  RangeBearingParameters sensor;
  sensor.range_stddev = 0.3;
  sensor.bearing_stddev = 0.02;
  return EkfSlam(UnicycleModel(Eigen::Vector2d(0.01, 0.004).asDiagonal()),
                 RangeBearingSensor(sensor));
}

/// A belief with `features` mapped features (ids 10, 11, ...) around the robot and a random
/// positive definite covariance.
SlamBelief randomBelief(std::mt19937_64& random, int features) {
  std::uniform_real_distribution<double> coordinate(-4.0, 4.0);
  SlamBelief belief;
  const int n = 3 + 2 * features;
  belief.mean.resize(n);
  belief.mean.head<3>() << 0.5, -0.2, 0.3;
  for (int k = 0; k < features; ++k) {
    belief.mean.segment<2>(3 + 2 * k) << coordinate(random), coordinate(random);
    belief.features.push_back(TargetId(10 + k));
  }
  belief.covariance = testing::randomPositiveDefinite(random, n, 0.01, 0.2);
  return belief;
}

/// The zero-innovation observation of mapped feature `index`.
RangeBearingObservation predictedObservation(const EkfSlam& filter, const SlamBelief& belief,
                                             int index) {
  return {belief.features[index], filter.sensor().observe(belief.pose(), belief.feature(index))};
}

TEST(EkfSlam, PredictTouchesOnlyTheRobotRowsAndColumns) {
  const EkfSlam filter = makeFilter();
  std::mt19937_64 random(41);
  const SlamBelief belief = randomBelief(random, 3);
  const UnicycleControl control{0.5, 0.3};
  const double dt = 0.4;
  const SlamBelief next = filter.predict(belief, control, dt);

  Eigen::Matrix3d F1;
  Eigen::Matrix<double, 3, 2> F2;
  const PlanarPose pose =
      filter.motion().propagate(belief.pose(), control, dt, Eigen::Vector2d::Zero(), &F1, &F2);
  const int n = belief.rows();
  ASSERT_EQ(next.rows(), n);
  EXPECT_TRUE(next.pose().isApprox(pose, 1e-15));
  EXPECT_EQ(next.mean.tail(n - 3), belief.mean.tail(n - 3));
  EXPECT_EQ(next.features, belief.features);
  // Feature block bit-for-bit unchanged; cross terms F1 P_rm; robot block eq. 11.
  EXPECT_EQ(next.covariance.bottomRightCorner(n - 3, n - 3),
            belief.covariance.bottomRightCorner(n - 3, n - 3));
  const Eigen::MatrixXd cross = F1 * belief.covariance.topRightCorner(3, n - 3);
  EXPECT_LE(testing::relativeDifference(next.covariance.topRightCorner(3, n - 3), cross), 1e-14);
  EXPECT_LE(
      testing::relativeDifference(next.covariance.bottomLeftCorner(n - 3, 3), cross.transpose()),
      1e-14);
  const Eigen::Matrix3d robot = F1 * belief.covariance.topLeftCorner<3, 3>() * F1.transpose() +
                                F2 * filter.motion().controlNoiseCovariance() * F2.transpose();
  EXPECT_LE(testing::relativeDifference(next.covariance.topLeftCorner<3, 3>(), robot), 1e-14);
  // And the same as the dense eq. 11 with F = blockdiag(F1, I).
  Eigen::MatrixXd F = Eigen::MatrixXd::Identity(n, n);
  F.topLeftCorner<3, 3>() = F1;
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(n, 2);
  G.topRows<3>() = F2;
  const Eigen::MatrixXd dense = F * belief.covariance * F.transpose() +
                                G * filter.motion().controlNoiseCovariance() * G.transpose();
  EXPECT_LE(testing::relativeDifference(next.covariance, dense), 1e-14);
}

/// The augmentation function (x, z) -> (x, g(x_r, z)) of a new feature.
Eigen::VectorXd augmentationFunction(const EkfSlam& filter, const Eigen::VectorXd& state_and_z) {
  const int n = static_cast<int>(state_and_z.size()) - 2;
  Eigen::VectorXd result(n + 2);
  result.head(n) = state_and_z.head(n);
  result.tail<2>() = filter.sensor().inverse(state_and_z.head<3>(), state_and_z.tail<2>());
  return result;
}

TEST(EkfSlam, AugmentationAppendsTheInverseObservationWithTheLinearisedCovariance) {
  const EkfSlam filter = makeFilter();
  std::mt19937_64 random(43);
  const SlamBelief belief = randomBelief(random, 2);
  const int n = belief.rows();
  const RangeBearingObservation fresh{TargetId(99), Eigen::Vector2d(3.0, 0.2)};
  const SlamBelief next = filter.update(belief, std::span(&fresh, 1));

  ASSERT_EQ(next.rows(), n + 2);
  ASSERT_EQ(next.features.size(), 3u);
  EXPECT_EQ(next.features.back(), TargetId(99));
  EXPECT_EQ(next.featureIndex(TargetId(99)), 2);
  EXPECT_EQ(next.mean.head(n), belief.mean);
  EXPECT_TRUE(
      next.feature(2).isApprox(filter.sensor().inverse(belief.pose(), fresh.measurement), 1e-15));

  // Dense reference: J blockdiag(P, R) J^T with J the full Jacobian of the augmentation function
  // with respect to (x, z), by central differences (independent of the core's G matrices).
  Eigen::VectorXd point(n + 2);
  point << belief.mean, fresh.measurement;
  Eigen::MatrixXd J(n + 2, n + 2);
  for (int column = 0; column < n + 2; ++column) {
    const double step = 1e-5;
    Eigen::VectorXd plus = point;
    Eigen::VectorXd minus = point;
    plus(column) += step;
    minus(column) -= step;
    J.col(column) =
        (augmentationFunction(filter, plus) - augmentationFunction(filter, minus)) / (2.0 * step);
  }
  Eigen::MatrixXd joint = Eigen::MatrixXd::Zero(n + 2, n + 2);
  joint.topLeftCorner(n, n) = belief.covariance;
  joint.bottomRightCorner<2, 2>() = filter.sensor().noiseCovariance();
  const Eigen::MatrixXd reference = J * joint * J.transpose();
  EXPECT_LE(testing::relativeDifference(next.covariance, reference), 1e-8);
  EXPECT_EQ(next.covariance.topLeftCorner(n, n), belief.covariance);

  // The same with the analytic Jacobians G_pose, G_z assembled densely: exact up to round-off.
  Eigen::Matrix<double, 2, 3> G_pose;
  Eigen::Matrix2d G_z;
  filter.sensor().inverse(belief.pose(), fresh.measurement, &G_pose, &G_z);
  Eigen::MatrixXd J_analytic = Eigen::MatrixXd::Identity(n + 2, n + 2);
  J_analytic.block(n, 0, 2, n).setZero();
  J_analytic.block<2, 3>(n, 0) = G_pose;
  J_analytic.bottomRightCorner<2, 2>() = G_z;
  EXPECT_LE(
      testing::relativeDifference(next.covariance, J_analytic * joint * J_analytic.transpose()),
      1e-14);
  EXPECT_TRUE(next.covariance.isApprox(next.covariance.transpose(), 1e-15));
}

TEST(EkfSlam, SequentialInPlaceCovarianceUpdateEqualsTheBatchUpdate) {
  const EkfSlam filter = makeFilter();
  std::mt19937_64 random(47);
  for (int trial = 0; trial < 20; ++trial) {
    const SlamBelief belief = randomBelief(random, 4);
    const std::vector<RangeBearingObservation> observations = {
        predictedObservation(filter, belief, 0), predictedObservation(filter, belief, 2),
        predictedObservation(filter, belief, 3)};
    const SlamBelief batch = filter.update(belief, observations);

    Eigen::MatrixXd sequential = belief.covariance;
    for (int index : {0, 2, 3}) {
      filter.updateCovarianceInPlace(belief.pose(), belief.feature(index), index, &sequential);
    }
    EXPECT_LE((batch.covariance - sequential).norm(), 1e-10 * belief.covariance.norm());
    // Zero innovation: the mean stays.
    EXPECT_LE((batch.mean - belief.mean).norm(), 1e-12);
  }
}

TEST(EkfSlam, UpdateReducesTheTraceAndTheCovarianceInTheMatrixSense) {
  const EkfSlam filter = makeFilter();
  std::mt19937_64 random(53);
  for (int trial = 0; trial < 20; ++trial) {
    const SlamBelief belief = randomBelief(random, 3);
    std::vector<RangeBearingObservation> observations = {predictedObservation(filter, belief, 1)};
    observations[0].measurement += Eigen::Vector2d(0.2, -0.03);
    const SlamBelief next = filter.update(belief, observations);
    EXPECT_LT(next.covariance.trace(), belief.covariance.trace());
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(belief.covariance - next.covariance)
                  .eigenvalues()
                  .minCoeff(),
              -1e-12);
    EXPECT_GT(
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(next.covariance).eigenvalues().minCoeff(),
        0.0);
    EXPECT_GT((next.mean - belief.mean).norm(), 0.0);
  }
}

TEST(EkfSlam, TwoFeaturesInOneBatchEqualTwoSequentialUpdates) {
  const EkfSlam filter = makeFilter();
  std::mt19937_64 random(59);
  const SlamBelief belief = randomBelief(random, 3);
  const RangeBearingObservation first = predictedObservation(filter, belief, 0);
  const RangeBearingObservation second = predictedObservation(filter, belief, 2);
  const std::vector<RangeBearingObservation> both = {first, second};
  const SlamBelief batch = filter.update(belief, both);
  const SlamBelief sequential =
      filter.update(filter.update(belief, std::span(&first, 1)), std::span(&second, 1));
  EXPECT_LE(testing::relativeDifference(batch.covariance, sequential.covariance), 1e-10);
  EXPECT_LE((batch.mean - sequential.mean).norm(), 1e-12);
}

TEST(EkfSlam, AMappedFeatureObservedTwiceInOneBatchCountsAsTwoMeasurements) {
  const EkfSlam filter = makeFilter();
  std::mt19937_64 random(61);
  const SlamBelief belief = randomBelief(random, 2);
  const RangeBearingObservation observation = predictedObservation(filter, belief, 1);
  const std::vector<RangeBearingObservation> twice = {observation, observation};
  const SlamBelief batch = filter.update(belief, twice);
  const SlamBelief sequential =
      filter.update(filter.update(belief, std::span(&observation, 1)), std::span(&observation, 1));
  ASSERT_EQ(batch.rows(), belief.rows());
  EXPECT_LE(testing::relativeDifference(batch.covariance, sequential.covariance), 1e-10);
}

TEST(EkfSlam, ANewFeatureObservedTwiceInOneBatchIsMappedOnce) {
  const EkfSlam filter = makeFilter();
  std::mt19937_64 random(67);
  const SlamBelief belief = randomBelief(random, 1);
  const RangeBearingObservation first{TargetId(50), Eigen::Vector2d(2.0, 0.1)};
  const RangeBearingObservation again{TargetId(50), Eigen::Vector2d(2.1, 0.11)};
  const std::vector<RangeBearingObservation> twice = {first, again};
  const SlamBelief next = filter.update(belief, twice);
  ASSERT_EQ(next.rows(), belief.rows() + 2);
  ASSERT_EQ(next.features.size(), 2u);
  EXPECT_EQ(next.featureIndex(TargetId(50)), 1);
  // The second observation is an update of the feature the first one mapped.
  const SlamBelief mapped = filter.update(belief, std::span(&first, 1));
  const SlamBelief expected = filter.update(mapped, std::span(&again, 1));
  EXPECT_LE(testing::relativeDifference(next.covariance, expected.covariance), 1e-12);
  EXPECT_LE(testing::relativeDifference(next.mean, expected.mean), 1e-12);
}

TEST(EkfSlam, NewFeaturesAreMappedFromTheUpdatedPose) {
  const EkfSlam filter = makeFilter();
  std::mt19937_64 random(71);
  const SlamBelief belief = randomBelief(random, 2);
  RangeBearingObservation known = predictedObservation(filter, belief, 0);
  known.measurement += Eigen::Vector2d(0.1, 0.02);
  const RangeBearingObservation fresh{TargetId(77), Eigen::Vector2d(2.5, -0.3)};
  const std::vector<RangeBearingObservation> mixed = {fresh, known};
  const SlamBelief next = filter.update(belief, mixed);
  const SlamBelief updated = filter.update(belief, std::span(&known, 1));
  ASSERT_EQ(next.rows(), belief.rows() + 2);
  EXPECT_LE((next.mean.head(belief.rows()) - updated.mean).norm(), 1e-12);
  EXPECT_TRUE(
      next.feature(2).isApprox(filter.sensor().inverse(updated.pose(), fresh.measurement), 1e-12));
}

TEST(EkfSlam, FeatureIndexFollowsTheOrderOfMapping) {
  SlamBelief belief;
  belief.features = {TargetId(4), TargetId(1), TargetId(9)};
  EXPECT_EQ(belief.featureIndex(TargetId(4)), 0);
  EXPECT_EQ(belief.featureIndex(TargetId(9)), 2);
  EXPECT_EQ(belief.featureIndex(TargetId(5)), -1);
}

}  // namespace
}  // namespace igmpc
