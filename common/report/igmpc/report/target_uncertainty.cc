// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/target_uncertainty.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "igmpc/core/error.h"

namespace igmpc::report {

std::optional<Eigen::MatrixXd> finalCovariance(const TargetTrack& target,
                                               const std::string& matrix_kind) {
  if (matrix_kind != "information" && matrix_kind != "covariance") {
    throw InvalidArgument(
        "finalCovariance: matrix_kind must be \"information\" or "
        "\"covariance\", got \"" +
        matrix_kind + "\"");
  }
  const std::vector<double>& values = target.final_matrix;
  if (values.empty()) return std::nullopt;
  const int size = static_cast<int>(std::lround(std::sqrt(static_cast<double>(values.size()))));
  if (size < 2 || static_cast<std::size_t>(size * size) != values.size()) {
    throw InvalidArgument("finalCovariance: target " + std::to_string(target.id.value) +
                          " has a final matrix of " + std::to_string(values.size()) +
                          " numbers; expected a square matrix of at least 2 x 2 (4 or 9)");
  }
  Eigen::MatrixXd matrix(size, size);
  for (int r = 0; r < size; ++r) {
    for (int c = 0; c < size; ++c) matrix(r, c) = values[static_cast<std::size_t>(r * size + c)];
  }
  if (!matrix.allFinite()) return std::nullopt;
  const Eigen::MatrixXd symmetric = 0.5 * (matrix + matrix.transpose());
  const Eigen::LLT<Eigen::MatrixXd> factor(symmetric);
  if (factor.info() != Eigen::Success) return std::nullopt;
  if (matrix_kind == "covariance") return symmetric;
  const Eigen::MatrixXd covariance = factor.solve(Eigen::MatrixXd::Identity(size, size));
  if (!covariance.allFinite()) return std::nullopt;
  return covariance;
}

std::optional<Eigen::Matrix2d> horizontalCovariance(const TargetTrack& target,
                                                    const std::string& matrix_kind) {
  const std::optional<Eigen::MatrixXd> covariance = finalCovariance(target, matrix_kind);
  if (!covariance) return std::nullopt;
  return Eigen::Matrix2d(covariance->topLeftCorner<2, 2>());
}

std::optional<std::vector<double>> finalEstimate(const TargetTrack& target) {
  for (auto it = target.estimates.rbegin(); it != target.estimates.rend(); ++it) {
    if (!it->empty()) return *it;
  }
  return std::nullopt;
}

}  // namespace igmpc::report
