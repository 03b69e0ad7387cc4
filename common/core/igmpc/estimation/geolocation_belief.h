// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <vector>

#include "igmpc/core/ids.h"

namespace igmpc {

/// Belief about one stationary ground target: estimate x_fj and information matrix I_j (eq. 15).
struct TargetBelief {
  TargetId id;                                            ///< The target.
  Eigen::Vector3d estimate = Eigen::Vector3d::Zero();     ///< World ENU [m].
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();  ///< [1/m^2].

  /// P_j = I_j^-1 [m^2].
  Eigen::Matrix3d covariance() const;
};

/// Block-diagonal information over all targets detected so far (eq. 15), kept sorted by id.
/// A value type: filters return new beliefs so a search can branch by value.
class GeolocationBelief {
 public:
  GeolocationBelief() = default;
  /// Sorts `targets` by id; throws InvalidArgument if an id appears twice.
  explicit GeolocationBelief(std::vector<TargetBelief> targets);

  /// Every target detected so far, sorted by id.
  const std::vector<TargetBelief>& targets() const { return targets_; }
  /// How many targets have been detected.
  std::size_t size() const { return targets_.size(); }

  /// True if the target has been detected.
  bool contains(TargetId id) const { return find(id) != nullptr; }
  /// Null when the target has not been detected yet.
  const TargetBelief* find(TargetId id) const;
  /// Throws InvalidArgument if the target is unknown.
  const TargetBelief& at(TargetId id) const;

  /// Adds a newly detected target; throws if its id is already present.
  void insert(const TargetBelief& target);
  /// Mutable access for filters; throws if the target is unknown.
  TargetBelief& mutableAt(TargetId id);

 private:
  std::vector<TargetBelief> targets_;
};

}  // namespace igmpc
