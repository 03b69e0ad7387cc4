// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <algorithm>
#include <random>

namespace igmpc::testing {

/// |a - b| / max(|a|, |b|) in the Frobenius norm.
inline double relativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(a.norm(), b.norm());
}

/// A uniformly distributed rotation, drawn from `random` (so tests stay seeded and repeatable).
inline Eigen::Matrix3d randomRotation(std::mt19937_64& random) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Quaterniond rotation(normal(random), normal(random), normal(random), normal(random));
  rotation.normalize();
  return rotation.toRotationMatrix();
}

/// A random orthonormal basis of R^n (columns), from the QR factorisation of a Gaussian matrix.
inline Eigen::MatrixXd randomOrthonormal(std::mt19937_64& random, int n) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd gaussian(n, n);
  for (int i = 0; i < n * n; ++i) gaussian(i) = normal(random);
  return Eigen::HouseholderQR<Eigen::MatrixXd>(gaussian).householderQ();
}

/// A symmetric positive definite n x n matrix whose eigenvalues lie in [smallest, largest].
inline Eigen::MatrixXd randomPositiveDefinite(std::mt19937_64& random, int n, double smallest,
                                              double largest) {
  std::uniform_real_distribution<double> eigenvalue(smallest, largest);
  Eigen::VectorXd eigenvalues(n);
  for (int i = 0; i < n; ++i) eigenvalues(i) = eigenvalue(random);
  const Eigen::MatrixXd basis = randomOrthonormal(random, n);
  const Eigen::MatrixXd matrix = basis * eigenvalues.asDiagonal() * basis.transpose();
  return 0.5 * (matrix + matrix.transpose());
}

/// A symmetric positive semi-definite n x n matrix of the given rank, eigenvalues in (0, largest].
inline Eigen::MatrixXd randomPositiveSemiDefinite(std::mt19937_64& random, int n, int rank,
                                                  double largest) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd factor(n, rank);
  for (int i = 0; i < n * rank; ++i) factor(i) = normal(random);
  const Eigen::MatrixXd matrix = factor * factor.transpose();
  return matrix * (largest / matrix.norm());
}

}  // namespace igmpc::testing
