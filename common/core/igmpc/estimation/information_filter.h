// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <span>

#include "igmpc/core/ids.h"
#include "igmpc/estimation/geolocation_belief.h"
#include "igmpc/models/uav_model.h"
#include "igmpc/sensors/bearing_elevation_camera.h"

namespace igmpc {

/// One robot's information about one target from one observation (eqs. 16-17), in additive
/// form. With H and mu evaluated at the linearisation point x_lin (the fused estimate x_fj(k)):
///   information        = H^T R^-1 H
///   information_vector = H^T R^-1 (mu + H x_lin),  mu = z - h(x_r, x_lin)
/// Fusing adds `information` to I_j and `information_vector` to y_j = I_j x_fj, which reproduces
/// eq. 16 exactly when every contribution of a step shares x_lin, and makes fusion commutative.
struct InformationContribution {
  RobotId robot;                                                 ///< The robot that observed.
  TargetId target;                                               ///< The target observed.
  int step = 0;                                                  ///< The step k of the observation.
  Eigen::Matrix3d information = Eigen::Matrix3d::Zero();         ///< H^T R^-1 H [1/m^2].
  Eigen::Vector3d information_vector = Eigen::Vector3d::Zero();  ///< H^T R^-1 (mu + H x_lin) [1/m].
};

/// Settings for initialising a target from its first observation.
struct TargetInitialisation {
  double ground_height = 0.0;  ///< Height of the ground plane the ray is cut with [m].
  /// Standard deviation of the ground-height prior [m]: the documented regulariser that makes the
  /// rank-2 first observation invertible (information 1/sigma^2 on z).
  double ground_height_stddev = 10.0;
  /// Tiny isotropic information [1/m^2] so the block stays positive definite in x and y too.
  double regulariser = 1e-9;
};

/// Extended Information Filter for multi-robot geolocation (Section 2.2.2). Robot poses are known
/// (GPS), targets are stationary, so there is no prediction step.
class InformationFilter {
 public:
  /// Contribution of one observation `measurement` of `target` from `pose`.
  static InformationContribution contribution(const BearingElevationCamera& camera, RobotId robot,
                                              int step, const UavPose& pose,
                                              const TargetBelief& target,
                                              const Eigen::Vector2d& measurement);

  /// Information-only contribution H^T R^-1 H at the estimate (eq. 26: what planning predicts).
  static Eigen::Matrix3d predictedInformation(const BearingElevationCamera& camera,
                                              const UavPose& pose, const Eigen::Vector3d& estimate);

  /// Fuses contributions into a new belief (eq. 16). Order of `contributions` does not matter.
  /// Throws InvalidArgument for a contribution about an unknown target.
  static GeolocationBelief fuse(const GeolocationBelief& belief,
                                std::span<const InformationContribution> contributions);

  /// A new target from its first observation: the ray cut with the ground plane, with
  /// information H^T R^-1 H (eq. 16 on a zero prior) plus the ground-height prior.
  /// Throws InvalidArgument if the ray does not reach the ground.
  static TargetBelief initialise(const BearingElevationCamera& camera, TargetId id,
                                 const UavPose& pose, const Eigen::Vector2d& measurement,
                                 const TargetInitialisation& settings);
};

}  // namespace igmpc
