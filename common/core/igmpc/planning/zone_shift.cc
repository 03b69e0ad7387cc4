// SPDX-License-Identifier: Apache-2.0
#include "igmpc/planning/zone_shift.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "igmpc/core/error.h"
#include "igmpc/estimation/information_filter.h"

namespace igmpc {
namespace {

/// Rolls a UAV can fly in the coming step: its options and a sweep of its admissible range.
std::vector<double> reachableRolls(const PlanningUav& uav, const UavPose& pose) {
  const UavParameters& limits = uav.model.parameters();
  const double low = std::max(-limits.bank_limit, pose.roll - limits.roll_rate_limit);
  const double high = std::min(limits.bank_limit, pose.roll + limits.roll_rate_limit);
  std::vector<double> rolls;
  for (double option : uav.roll_options) {
    if (uav.model.admissible(pose, option)) rolls.push_back(option);
  }
  constexpr int kSweep = 9;
  for (int s = 0; s < kSweep; ++s) rolls.push_back(low + (high - low) * s / (kSweep - 1));
  return rolls;
}

}  // namespace

std::vector<double> nextUpdateShiftStddev(const std::vector<PlanningUav>& uavs,
                                          const std::vector<UavPose>& poses,
                                          const GeolocationBelief& belief, double step_seconds) {
  if (uavs.size() != poses.size()) {
    throw InvalidArgument("nextUpdateShiftStddev: one pose per UAV expected");
  }
  const std::vector<TargetBelief>& targets = belief.targets();
  std::vector<Eigen::Matrix3d> bound(targets.size(), Eigen::Matrix3d::Zero());
  for (std::size_t i = 0; i < uavs.size(); ++i) {
    for (double roll : reachableRolls(uavs[i], poses[i])) {
      const UavPose next = uavs[i].model.propagate(poses[i], roll, step_seconds);
      for (std::size_t j = 0; j < targets.size(); ++j) {
        if (!uavs[i].camera.visible(next, targets[j].estimate)) continue;
        bound[j] +=
            InformationFilter::predictedInformation(uavs[i].camera, next, targets[j].estimate);
      }
    }
  }
  std::vector<double> shifts;
  for (std::size_t j = 0; j < targets.size(); ++j) {
    if (bound[j].isZero(0.0)) {
      shifts.push_back(0.0);
      continue;
    }
    const Eigen::Matrix3d removed =
        targets[j].covariance() - (targets[j].information + bound[j]).inverse();
    const Eigen::Matrix2d horizontal =
        0.5 * (removed.topLeftCorner<2, 2>() + removed.topLeftCorner<2, 2>().transpose());
    const double largest =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(horizontal, Eigen::EigenvaluesOnly)
            .eigenvalues()
            .maxCoeff();
    shifts.push_back(std::sqrt(std::max(largest, 0.0)));
  }
  return shifts;
}

SafeRegion widenedForNextUpdate(const SafeRegion& region, const std::vector<double>& shift_stddev,
                                double sigmas, const std::vector<UavPose>& poses) {
  if (shift_stddev.size() != region.zones().size()) {
    throw InvalidArgument("widenedForNextUpdate: one shift per zone expected");
  }
  constexpr double kClearance = 1e-3;  // [m] left between a capped zone and the UAV
  std::vector<NoGoZone> zones = region.zones();
  for (std::size_t j = 0; j < zones.size(); ++j) {
    double radius = zones[j].radius + sigmas * shift_stddev[j];
    for (const UavPose& pose : poses) {
      const double distance = (Eigen::Vector2d(pose.x, pose.y) - zones[j].centre).norm();
      if (distance >= zones[j].radius) radius = std::min(radius, distance - kClearance);
    }
    zones[j].radius = std::max(zones[j].radius, radius);
  }
  return SafeRegion(region.area(), std::move(zones));
}

}  // namespace igmpc
