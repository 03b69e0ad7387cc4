// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace igmpc {

/// Eigenvalues of a symmetric 3x3 matrix in ascending order, in closed form: the trigonometric
/// solution of the characteristic cubic of the deviator A - (tr A / 3) I (O. K. Smith, "Eigenvalues
/// of a symmetric 3 x 3 matrix", CACM 4(4), 1961). Reads the lower triangle only.
///
/// Why not always: near a double eigenvalue the cosine argument r tends to +-1, where acos
/// amplifies rounding by 1 / sqrt(1 - r^2). Beyond |r| = 1 - 1e-5 (and for non-finite input) the
/// iterative solver takes over, so every eigenvalue stays within about 1e-12 * ||A|| of Eigen's
/// SelfAdjointEigenSolver. A diagonal matrix returns its sorted diagonal exactly.
inline Eigen::Vector3d symmetricEigenvalues3(const Eigen::Matrix3d& matrix) {
  const double a00 = matrix(0, 0), a11 = matrix(1, 1), a22 = matrix(2, 2);
  const double a10 = matrix(1, 0), a20 = matrix(2, 0), a21 = matrix(2, 1);
  const double off_diagonal = a10 * a10 + a20 * a20 + a21 * a21;
  if (off_diagonal == 0.0) {
    Eigen::Vector3d diagonal(a00, a11, a22);
    std::sort(diagonal.data(), diagonal.data() + 3);
    return diagonal;
  }
  const double mean = (a00 + a11 + a22) / 3.0;
  const double d0 = a00 - mean, d1 = a11 - mean, d2 = a22 - mean;
  const double spread2 = (d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * off_diagonal) / 6.0;
  const double spread = std::sqrt(spread2);
  // det(A - mean I) / (2 spread^3): the cosine of three times the angle of the largest root.
  const double determinant =
      d0 * (d1 * d2 - a21 * a21) - a10 * (a10 * d2 - a21 * a20) + a20 * (a10 * a21 - d1 * a20);
  const double r = determinant / (2.0 * spread2 * spread);
  if (!(std::abs(r) <= 1.0 - 1e-5)) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(matrix, Eigen::EigenvaluesOnly);
    return solver.eigenvalues();
  }
  const double angle = std::acos(r) / 3.0;
  const double largest = mean + 2.0 * spread * std::cos(angle);
  const double smallest = mean + 2.0 * spread * std::cos(angle + 2.0 * std::numbers::pi / 3.0);
  const double middle = 3.0 * mean - largest - smallest;
  return {smallest, std::clamp(middle, smallest, largest), largest};
}

}  // namespace igmpc
