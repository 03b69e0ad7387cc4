// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "igmpc/mission/mission_record.h"

namespace igmpc::report {

/// The covariance of a target's final estimate, from TargetTrack::final_matrix read as
/// `matrix_kind` ("information": a row-major n x n information matrix that is inverted;
/// "covariance": used as is). Returns nullopt when the matrix is empty (never detected) or
/// not positive definite (an information matrix with an unobservable direction has no finite
/// covariance). Throws InvalidArgument when the matrix is not square or the kind is unknown.
std::optional<Eigen::MatrixXd> finalCovariance(const TargetTrack& target,
                                               const std::string& matrix_kind);

/// The horizontal (x, y) marginal: the top-left 2 x 2 block of finalCovariance().
std::optional<Eigen::Matrix2d> horizontalCovariance(const TargetTrack& target,
                                                    const std::string& matrix_kind);

/// The last non-empty per-step estimate of `target`, or nullopt if it was never detected.
std::optional<std::vector<double>> finalEstimate(const TargetTrack& target);

}  // namespace igmpc::report
