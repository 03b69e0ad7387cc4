// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <span>

#include "igmpc/estimation/slam_belief.h"
#include "igmpc/models/unicycle_model.h"
#include "igmpc/sensors/range_bearing_sensor.h"

namespace igmpc {

/// EKF-SLAM with a unicycle robot and a range-bearing sensor (eqs. 10-14). Returns new beliefs.
class EkfSlam {
 public:
  /// The filter of a robot with motion model `motion` and sensor `sensor`.
  EkfSlam(const UnicycleModel& motion, const RangeBearingSensor& sensor);

  /// The robot's motion model.
  const UnicycleModel& motion() const { return motion_; }
  /// The robot's sensor.
  const RangeBearingSensor& sensor() const { return sensor_; }

  /// Prediction step (eq. 11). Only the robot rows and columns of P change.
  SlamBelief predict(const SlamBelief& belief, const UnicycleControl& control, double dt) const;

  /// Update with observations of mapped features (eqs. 13-14, one batch), then augmentation of
  /// the state with every feature seen for the first time (a new feature observed twice in the
  /// batch is mapped by its first observation and updated by the others).
  SlamBelief update(const SlamBelief& belief,
                    std::span<const RangeBearingObservation> observations) const;

  /// Covariance-only prediction in place (eq. 24, first line), for planning.
  void predictCovarianceInPlace(const PlanarPose& pose, const UnicycleControl& control, double dt,
                                Eigen::MatrixXd* covariance) const;

  /// Covariance-only update in place for an observation of mapped feature `index` from `pose`
  /// (eq. 24: P - K S K^T), for planning under Assumptions I and II. The range and bearing rows are
  /// applied one after the other, which equals the joint update because R is diagonal.
  void updateCovarianceInPlace(const PlanarPose& pose, const Eigen::Vector2d& feature, int index,
                               Eigen::MatrixXd* covariance) const;

 private:
  SlamBelief augment(const SlamBelief& belief, const RangeBearingObservation& observation) const;

  UnicycleModel motion_;
  RangeBearingSensor sensor_;
};

}  // namespace igmpc
