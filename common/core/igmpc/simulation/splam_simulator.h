// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "igmpc/core/ids.h"
#include "igmpc/estimation/slam_belief.h"
#include "igmpc/models/unicycle_model.h"
#include "igmpc/sensors/range_bearing_sensor.h"

namespace igmpc {

/// A point feature's true position.
struct SimulatedFeature {
  TargetId id;                                         ///< The feature.
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< World (x, y) [m].
};

/// Ground truth of SPLAM: the robot moves with the commanded control plus process noise drawn
/// from Sigma (eq. 1), the sensor measures every visible feature with noise R, all from one seeded
/// std::mt19937_64 (motion noise first, then features in id order).
class SplamSimulator {
 public:
  /// The world at step 0: the robot at `initial_pose`; a step lasts `step_seconds` [s]; the noise
  /// stream is seeded with `seed`.
  SplamSimulator(const UnicycleModel& motion, const RangeBearingSensor& sensor,
                 const PlanarPose& initial_pose, std::vector<SimulatedFeature> features,
                 double step_seconds, std::uint64_t seed);

  /// The current step k (0 before the first advance).
  int step() const { return step_; }
  /// The robot's true pose at the current step.
  const PlanarPose& pose() const { return pose_; }
  /// The features and their true positions.
  const std::vector<SimulatedFeature>& features() const { return features_; }

  /// Moves the robot one step with `control` plus process noise drawn from Sigma (eq. 1) and
  /// advances the step.
  void advance(const UnicycleControl& control);
  /// Measurements of the current step (after `advance`); also usable at step 0.
  std::vector<RangeBearingObservation> observe();

 private:
  UnicycleModel motion_;
  RangeBearingSensor sensor_;
  PlanarPose pose_;
  std::vector<SimulatedFeature> features_;
  double step_seconds_;
  int step_ = 0;
  std::mt19937_64 random_;
};

}  // namespace igmpc
