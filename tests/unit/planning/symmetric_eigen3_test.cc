// SPDX-License-Identifier: Apache-2.0
#include "igmpc/core/symmetric_eigen3.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <cmath>
#include <random>
#include <vector>

#include "igmpc/objectives/objective.h"

namespace igmpc {
namespace {

Eigen::Matrix3d randomRotation(std::mt19937_64& random) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Matrix3d matrix;
  for (int i = 0; i < 9; ++i) matrix(i) = normal(random);
  return Eigen::HouseholderQR<Eigen::Matrix3d>(matrix).householderQ();
}

/// The largest distance between the closed form and Eigen's iterative solver, in units of the
/// matrix's largest eigenvalue magnitude.
double relativeError(const Eigen::Matrix3d& matrix) {
  const Eigen::Vector3d closed = symmetricEigenvalues3(matrix);
  const Eigen::Vector3d iterative =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(matrix, Eigen::EigenvaluesOnly).eigenvalues();
  const double scale = std::max(iterative.cwiseAbs().maxCoeff(), 1e-300);
  return (closed - iterative).cwiseAbs().maxCoeff() / scale;
}

TEST(SymmetricEigenvalues3, MatchesTheIterativeSolverOnRandomMatrices) {
  std::mt19937_64 random(1);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> exponent(-9.0, 6.0);
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    Eigen::Matrix3d matrix;
    for (int i = 0; i < 9; ++i) matrix(i) = normal(random);
    matrix = 0.5 * (matrix + matrix.transpose()).eval() * std::pow(10.0, exponent(random));
    if (k % 2 == 0) matrix = matrix * matrix.transpose();  // positive semidefinite, as information
    worst = std::max(worst, relativeError(matrix));
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(SymmetricEigenvalues3, StaysAccurateNearRepeatedEigenvalues) {
  std::mt19937_64 random(2);
  double worst = 0.0;
  for (double gap : {0.0, 1e-15, 1e-12, 1e-9, 1e-7, 1e-5, 1e-3, 1e-1}) {
    for (int k = 0; k < 200; ++k) {
      const Eigen::Matrix3d rotation = randomRotation(random);
      const double base = 0.01 * (1 + k);
      // A double eigenvalue at the bottom, at the top, and a triple one.
      for (const Eigen::Vector3d& spectrum :
           {Eigen::Vector3d(base, base + gap, 5.0 * base),
            Eigen::Vector3d(base, 7.0 * base, 7.0 * base + gap),
            Eigen::Vector3d(base, base + gap, base + 2.0 * gap)}) {
        const Eigen::Matrix3d matrix = rotation * spectrum.asDiagonal() * rotation.transpose();
        worst = std::max(worst, relativeError(matrix));
      }
    }
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(SymmetricEigenvalues3, ReturnsADiagonalExactlyAndInAscendingOrder) {
  const Eigen::Matrix3d diagonal = Eigen::Vector3d(3.0, -1.0, 2.0).asDiagonal();
  EXPECT_EQ(symmetricEigenvalues3(diagonal), Eigen::Vector3d(-1.0, 2.0, 3.0));
  std::mt19937_64 random(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    Eigen::Matrix3d matrix;
    for (int i = 0; i < 9; ++i) matrix(i) = normal(random);
    matrix = (matrix + matrix.transpose()).eval();
    const Eigen::Vector3d values = symmetricEigenvalues3(matrix);
    EXPECT_LE(values(0), values(1));
    EXPECT_LE(values(1), values(2));
  }
}

TEST(SymmetricEigenvalues3, ObjectiveOfThreeByThreeBlocksMatchesTheGeneralPath) {
  // Objective::value on 3x3 blocks takes the closed form; on dynamic blocks, Eigen's solver.
  std::mt19937_64 random(4);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (Measure measure : {Measure::kMinEigenvalue, Measure::kMaxEigenvalue}) {
    const Objective objective(measure, MatrixKind::kInformation);
    for (int k = 0; k < 200; ++k) {
      std::vector<Eigen::Matrix3d> fixed;
      std::vector<Eigen::MatrixXd> dynamic;
      for (int b = 0; b < 3; ++b) {
        Eigen::Matrix3d root;
        for (int i = 0; i < 9; ++i) root(i) = normal(random);
        fixed.push_back(root * root.transpose() + 0.01 * Eigen::Matrix3d::Identity());
        dynamic.push_back(fixed.back());
      }
      const double closed = objective.value(std::span<const Eigen::Matrix3d>(fixed));
      const double general = objective.value(std::span<const Eigen::MatrixXd>(dynamic));
      EXPECT_NEAR(closed, general, 1e-12 * std::max(1.0, std::abs(general)));
    }
  }
}

}  // namespace
}  // namespace igmpc
