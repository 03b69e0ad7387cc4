// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <vector>

#include "igmpc/core/ids.h"
#include "igmpc/models/unicycle_model.h"

namespace igmpc {

/// EKF-SLAM belief (Section 2.2.1): state x = (x_r, x_f1, ..., x_fm) with the robot pose in rows
/// 0-2 and feature k (2D) in rows 3 + 2k, 4 + 2k; `features[k]` is the id of feature k.
struct SlamBelief {
  Eigen::VectorXd mean;            ///< x: the robot pose [m, m, rad], then each feature [m].
  Eigen::MatrixXd covariance;      ///< P, with the rows and columns of `mean`.
  std::vector<TargetId> features;  ///< The id of each mapped feature, in state order.

  /// The robot pose estimate x_r (rows 0-2).
  PlanarPose pose() const { return mean.head<3>(); }
  /// The size of the state: 3 + 2 m for m mapped features.
  int rows() const { return static_cast<int>(mean.size()); }
  /// Index k of a feature in the state, or -1 if it has not been mapped.
  int featureIndex(TargetId id) const;
  /// The position estimate x_fk [m] of the feature with index k = `index`.
  Eigen::Vector2d feature(int index) const { return mean.segment<2>(3 + 2 * index); }
};

}  // namespace igmpc
