// SPDX-License-Identifier: Apache-2.0
#include "igmpc/estimation/information_filter.h"

#include <Eigen/Cholesky>
#include <map>
#include <string>

#include "igmpc/core/angles.h"
#include "igmpc/core/error.h"

namespace igmpc {

InformationContribution InformationFilter::contribution(const BearingElevationCamera& camera,
                                                        RobotId robot, int step,
                                                        const UavPose& pose,
                                                        const TargetBelief& target,
                                                        const Eigen::Vector2d& measurement) {
  Eigen::Matrix<double, 2, 3> H;
  const Eigen::Vector2d predicted = camera.observe(pose, target.estimate, &H);
  Eigen::Vector2d innovation = measurement - predicted;
  innovation(0) = wrapAngle(innovation(0));
  const Eigen::Matrix<double, 3, 2> HtRinv = H.transpose() * camera.noiseInformation();
  InformationContribution result;
  result.robot = robot;
  result.target = target.id;
  result.step = step;
  result.information = HtRinv * H;
  result.information_vector = HtRinv * (innovation + H * target.estimate);
  return result;
}

Eigen::Matrix3d InformationFilter::predictedInformation(const BearingElevationCamera& camera,
                                                        const UavPose& pose,
                                                        const Eigen::Vector3d& estimate) {
  Eigen::Matrix<double, 2, 3> H;
  camera.observe(pose, estimate, &H);
  return H.transpose() * camera.noiseInformation() * H;
}

GeolocationBelief InformationFilter::fuse(const GeolocationBelief& belief,
                                          std::span<const InformationContribution> contributions) {
  // Sum per target first, so the result does not depend on the order of contributions.
  struct Sum {
    Eigen::Matrix3d information = Eigen::Matrix3d::Zero();
    Eigen::Vector3d information_vector = Eigen::Vector3d::Zero();
  };
  std::map<TargetId, Sum> sums;
  for (const InformationContribution& c : contributions) {
    if (!belief.contains(c.target)) {
      throw InvalidArgument("InformationFilter::fuse: contribution for unknown target " +
                            std::to_string(c.target.value));
    }
    Sum& sum = sums[c.target];
    sum.information += c.information;
    sum.information_vector += c.information_vector;
  }
  GeolocationBelief fused = belief;
  for (const auto& [id, sum] : sums) {
    TargetBelief& target = fused.mutableAt(id);
    const Eigen::Vector3d information_vector =
        target.information * target.estimate + sum.information_vector;
    target.information += sum.information;
    target.information = 0.5 * (target.information + target.information.transpose()).eval();
    target.estimate = target.information.ldlt().solve(information_vector);
  }
  return fused;
}

TargetBelief InformationFilter::initialise(const BearingElevationCamera& camera, TargetId id,
                                           const UavPose& pose, const Eigen::Vector2d& measurement,
                                           const TargetInitialisation& settings) {
  const Eigen::Vector3d ray = camera.rayDirection(pose, measurement);
  const double drop = settings.ground_height - pose.altitude;
  if (!(ray.z() < -1e-6) || drop >= 0.0) {
    throw InvalidArgument("InformationFilter::initialise: ray of target " +
                          std::to_string(id.value) + " does not reach the ground plane");
  }
  TargetBelief target;
  target.id = id;
  target.estimate = pose.position() + ray * (drop / ray.z());
  target.information = predictedInformation(camera, pose, target.estimate) +
                       settings.regulariser * Eigen::Matrix3d::Identity();
  target.information(2, 2) += 1.0 / (settings.ground_height_stddev * settings.ground_height_stddev);
  return target;
}

}  // namespace igmpc
