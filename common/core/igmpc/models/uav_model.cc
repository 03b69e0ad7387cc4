// SPDX-License-Identifier: Apache-2.0
#include "igmpc/models/uav_model.h"

#include <unsupported/Eigen/AutoDiff>

#include "igmpc/core/angles.h"
#include "igmpc/core/error.h"

namespace igmpc {

UavModel::UavModel(const UavParameters& parameters) : parameters_(parameters) {
  if (!(parameters.speed > 0.0)) throw InvalidArgument("UavModel: speed must be > 0");
  if (!(parameters.bank_limit > 0.0 && parameters.bank_limit < kPi / 2.0)) {
    throw InvalidArgument("UavModel: bank_limit must be in (0, pi/2)");
  }
  if (!(parameters.roll_rate_limit > 0.0)) {
    throw InvalidArgument("UavModel: roll_rate_limit must be > 0");
  }
}

UavPose UavModel::propagate(const UavPose& pose, double roll_command, double dt,
                            Eigen::Matrix3d* J_pose) const {
  UavPose next = pose;
  integrateCoordinatedTurn(pose.x, pose.y, pose.heading, roll_command, parameters_.speed, dt,
                           &next.x, &next.y, &next.heading);
  next.heading = wrapAngle(next.heading);
  next.roll = roll_command;
  if (J_pose != nullptr) {
    // x and y move rigidly with the start point; the heading rotates the whole arc.
    const double dx = next.x - pose.x;
    const double dy = next.y - pose.y;
    *J_pose << 1.0, 0.0, -dy,  //
        0.0, 1.0, dx,          //
        0.0, 0.0, 1.0;
  }
  return next;
}

Eigen::Vector3d UavModel::rollJacobian(const UavPose& pose, double roll_command, double dt) const {
  using Scalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  const Scalar roll(roll_command, 1, 0);
  Scalar x_next, y_next, heading_next;
  integrateCoordinatedTurn(Scalar(pose.x), Scalar(pose.y), Scalar(pose.heading), roll,
                           parameters_.speed, dt, &x_next, &y_next, &heading_next);
  return {x_next.derivatives()(0), y_next.derivatives()(0), heading_next.derivatives()(0)};
}

bool UavModel::admissible(const UavPose& pose, double roll_command) const {
  if (std::abs(roll_command) > parameters_.bank_limit + 1e-12) return false;
  return std::abs(roll_command - pose.roll) <= parameters_.roll_rate_limit + 1e-12;
}

double UavModel::rollTowards(double current, double target) const {
  const double rate = parameters_.roll_rate_limit;
  if (std::abs(target - current) <= rate + 1e-12) return target;
  return target > current ? current + rate : current - rate;
}

double UavModel::turnRate(double roll) const {
  return kGravity * std::tan(roll) / parameters_.speed;
}

}  // namespace igmpc
