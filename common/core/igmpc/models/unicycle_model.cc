// SPDX-License-Identifier: Apache-2.0
#include "igmpc/models/unicycle_model.h"

#include <cmath>

#include "igmpc/core/angles.h"
#include "igmpc/core/error.h"

namespace igmpc {

UnicycleModel::UnicycleModel(const Eigen::Matrix2d& control_noise_covariance)
    : noise_covariance_(control_noise_covariance) {
  if (!noise_covariance_.allFinite() || noise_covariance_(0, 0) < 0.0 ||
      noise_covariance_(1, 1) < 0.0) {
    throw InvalidArgument("UnicycleModel: noise covariance must be finite and non-negative");
  }
}

PlanarPose UnicycleModel::propagate(const PlanarPose& pose, const UnicycleControl& control,
                                    double dt, const Eigen::Vector2d& noise,
                                    Eigen::Matrix3d* J_pose,
                                    Eigen::Matrix<double, 3, 2>* J_noise) const {
  const double velocity = control.velocity + noise(0);
  const double turn_rate = control.turn_rate + noise(1);
  const double c = std::cos(pose(2));
  const double s = std::sin(pose(2));
  PlanarPose next(pose(0) + velocity * dt * c, pose(1) + velocity * dt * s,
                  wrapAngle(pose(2) + turn_rate * dt));
  if (J_pose != nullptr) {
    *J_pose << 1.0, 0.0, -velocity * dt * s,  //
        0.0, 1.0, velocity * dt * c,          //
        0.0, 0.0, 1.0;
  }
  if (J_noise != nullptr) {
    *J_noise << dt * c, 0.0,  //
        dt * s, 0.0,          //
        0.0, dt;
  }
  return next;
}

}  // namespace igmpc
