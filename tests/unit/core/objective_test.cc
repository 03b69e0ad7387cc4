// SPDX-License-Identifier: Apache-2.0
#include "igmpc/objectives/objective.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "igmpc/core/error.h"
#include "random_matrices.h"

namespace igmpc {
namespace {

constexpr Measure kAllMeasures[] = {Measure::kTrace, Measure::kTracePerRow, Measure::kMinEigenvalue,
                                    Measure::kMaxEigenvalue, Measure::kLogDeterminant};

/// The measure of a matrix with eigenvalues 1, 2, 3 (rows = 3).
double expectedForEigenvalues123(Measure measure) {
  switch (measure) {
    case Measure::kTrace:
      return 6.0;
    case Measure::kTracePerRow:
      return 2.0;
    case Measure::kMinEigenvalue:
      return 1.0;
    case Measure::kMaxEigenvalue:
      return 3.0;
    case Measure::kLogDeterminant:
      return std::log(6.0);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

TEST(Objective, EveryMeasureOfADiagonalMatrix) {
  const Eigen::MatrixXd diagonal = Eigen::Vector3d(2.0, 1.0, 3.0).asDiagonal();
  for (Measure measure : kAllMeasures) {
    const Objective objective(measure, MatrixKind::kCovariance);
    EXPECT_NEAR(objective.value(diagonal), expectedForEigenvalues123(measure), 1e-14)
        << measureName(measure);
  }
}

TEST(Objective, EveryMeasureIsInvariantUnderRotation) {
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, -2.0, 0.5).normalized()).toRotationMatrix();
  const Eigen::Matrix3d rotated =
      rotation * Eigen::Vector3d(3.0, 1.0, 2.0).asDiagonal() * rotation.transpose();
  ASSERT_GT(std::abs(rotated(0, 1)), 0.1);  // genuinely not diagonal
  for (Measure measure : kAllMeasures) {
    const Objective objective(measure, MatrixKind::kInformation);
    EXPECT_NEAR(objective.value(Eigen::MatrixXd(rotated)), expectedForEigenvalues123(measure),
                1e-12)
        << measureName(measure);
    EXPECT_NEAR(objective.value(std::span<const Eigen::Matrix3d>(&rotated, 1)),
                expectedForEigenvalues123(measure), 1e-12)
        << measureName(measure);
  }
}

TEST(Objective, BlockDiagonalCombinationEqualsTheFullBlockDiagonalMatrix) {
  std::mt19937_64 random(83);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Eigen::Matrix3d> blocks3;
    std::vector<Eigen::MatrixXd> blocks;
    for (int k = 0; k < 4; ++k) {
      blocks3.push_back(testing::randomPositiveDefinite(random, 3, 0.01, 5.0));
      blocks.push_back(blocks3.back());
    }
    blocks.push_back(testing::randomPositiveDefinite(random, 2, 0.01, 5.0));  // mixed sizes
    Eigen::MatrixXd full = Eigen::MatrixXd::Zero(14, 14);
    Eigen::MatrixXd full3 = Eigen::MatrixXd::Zero(12, 12);
    int offset = 0;
    for (const Eigen::MatrixXd& block : blocks) {
      full.block(offset, offset, block.rows(), block.cols()) = block;
      if (offset < 12) full3.block(offset, offset, 3, 3) = block;
      offset += static_cast<int>(block.rows());
    }
    for (Measure measure : kAllMeasures) {
      const Objective objective(measure, MatrixKind::kInformation);
      const double tolerance = 1e-10 * std::max(1.0, std::abs(objective.value(full)));
      EXPECT_NEAR(objective.value(blocks), objective.value(full), tolerance)
          << measureName(measure);
      EXPECT_NEAR(objective.value(std::span<const Eigen::Matrix3d>(blocks3)),
                  objective.value(full3), tolerance)
          << measureName(measure);
    }
  }
}

TEST(Objective, MinimumEigenvalueOfBlocksIsTheSmallestOverTargetsAsInEquation20) {
  std::vector<Eigen::Matrix3d> blocks = {Eigen::Vector3d(5.0, 4.0, 6.0).asDiagonal(),
                                         Eigen::Vector3d(0.5, 9.0, 7.0).asDiagonal()};
  const Objective objective(Measure::kMinEigenvalue, MatrixKind::kInformation);
  EXPECT_DOUBLE_EQ(objective.value(std::span<const Eigen::Matrix3d>(blocks)), 0.5);
  const Objective largest(Measure::kMaxEigenvalue, MatrixKind::kInformation);
  EXPECT_DOUBLE_EQ(largest.value(std::span<const Eigen::Matrix3d>(blocks)), 9.0);
}

TEST(Objective, InformationIsMaximisedAndCovarianceMinimised) {
  const Objective information(Measure::kMinEigenvalue, MatrixKind::kInformation);
  const Objective covariance(Measure::kTrace, MatrixKind::kCovariance);
  EXPECT_TRUE(information.maximised());
  EXPECT_FALSE(covariance.maximised());
  EXPECT_DOUBLE_EQ(information.score(2.5), 2.5);
  EXPECT_DOUBLE_EQ(covariance.score(2.5), -2.5);
  // More information scores higher; more covariance scores lower.
  const Eigen::MatrixXd small = Eigen::Matrix3d::Identity();
  const Eigen::MatrixXd large = 2.0 * Eigen::Matrix3d::Identity();
  EXPECT_GT(information.score(information.value(large)),
            information.score(information.value(small)));
  EXPECT_LT(covariance.score(covariance.value(large)), covariance.score(covariance.value(small)));
}

TEST(Objective, LogDeterminantOfASingularMatrixIsMinusInfinity) {
  const Objective objective(Measure::kLogDeterminant, MatrixKind::kInformation);
  const Eigen::MatrixXd singular = Eigen::Vector3d(1.0, 0.0, 2.0).asDiagonal();
  EXPECT_EQ(objective.value(singular), -std::numeric_limits<double>::infinity());
}

TEST(Objective, NamesTheMeasureAndTheMatrix) {
  EXPECT_EQ(Objective(Measure::kMinEigenvalue, MatrixKind::kInformation).name(),
            "min_eig(information)");
  EXPECT_EQ(Objective(Measure::kTracePerRow, MatrixKind::kCovariance).name(),
            "trace_per_row(covariance)");
}

TEST(Objective, ParseMeasureRoundTripsEveryName) {
  for (Measure measure : kAllMeasures) EXPECT_EQ(parseMeasure(measureName(measure)), measure);
  EXPECT_EQ(parseMeasure("log_det"), Measure::kLogDeterminant);
}

TEST(Objective, ParseMeasureRejectsUnknownNamesAndSaysWhatItExpected) {
  for (const std::string text : {"", "Trace", "min_eigenvalue", "det", "trace "}) {
    try {
      parseMeasure(text);
      ADD_FAILURE() << "accepted '" << text << "'";
    } catch (const InvalidArgument& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("'" + text + "'"), std::string::npos) << message;
      EXPECT_NE(message.find("min_eig"), std::string::npos) << message;
      EXPECT_NE(message.find("trace_per_row"), std::string::npos) << message;
    }
  }
}

}  // namespace
}  // namespace igmpc
