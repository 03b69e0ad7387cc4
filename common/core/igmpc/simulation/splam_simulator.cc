// SPDX-License-Identifier: Apache-2.0
#include "igmpc/simulation/splam_simulator.h"

#include <Eigen/Cholesky>

#include "igmpc/core/angles.h"

namespace igmpc {

SplamSimulator::SplamSimulator(const UnicycleModel& motion, const RangeBearingSensor& sensor,
                               const PlanarPose& initial_pose,
                               std::vector<SimulatedFeature> features, double step_seconds,
                               std::uint64_t seed)
    : motion_(motion),
      sensor_(sensor),
      pose_(initial_pose),
      features_(std::move(features)),
      step_seconds_(step_seconds),
      random_(seed) {}

void SplamSimulator::advance(const UnicycleControl& control) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Matrix2d& sigma = motion_.controlNoiseCovariance();
  const Eigen::Vector2d noise(std::sqrt(sigma(0, 0)) * normal(random_),
                              std::sqrt(sigma(1, 1)) * normal(random_));
  pose_ = motion_.propagate(pose_, control, step_seconds_, noise);
  ++step_;
}

std::vector<RangeBearingObservation> SplamSimulator::observe() {
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Matrix2d R = sensor_.noiseCovariance();
  std::vector<RangeBearingObservation> observations;
  for (const SimulatedFeature& feature : features_) {
    if (!sensor_.visible(pose_, feature.position)) continue;
    Eigen::Vector2d z = sensor_.observe(pose_, feature.position);
    z(0) += std::sqrt(R(0, 0)) * normal(random_);
    z(1) = wrapAngle(z(1) + std::sqrt(R(1, 1)) * normal(random_));
    observations.push_back({feature.id, z});
  }
  return observations;
}

}  // namespace igmpc
