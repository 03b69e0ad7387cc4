// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "igmpc/constraints/no_go_zone.h"
#include "igmpc/estimation/ekf_slam.h"
#include "igmpc/objectives/objective.h"
#include "igmpc/planning/safety_lookahead.h"

namespace igmpc {

/// The N-step prediction of SPLAM (eqs. 24-25) under Assumptions I and II: no new features, zero
/// innovations (the mean follows the noise-free model), visibility of mapped features predicted
/// from the mean. A tree-search problem for ExhaustiveTreeSearch.
class SplamPrediction {
 public:
  using Control = UnicycleControl;  ///< (v [m/s], w [rad/s]), held over a decision.

  /// A node of the search tree: the robot's state after the decisions on its path.
  struct Node {
    PlanarPose pose = PlanarPose::Zero();  ///< The noise-free predicted pose [m, m, rad].
    Eigen::MatrixXd covariance;            ///< The predicted SLAM covariance P (eq. 24).
    int observations = 0;  ///< Feature observations predicted along the path from the root.
  };

  /// The problem from `belief` (its mean and covariance at step k) with the control `options`
  /// (Nw of them) and steps of `step_seconds` [s]. `filter` must outlive it. Throws
  /// InvalidArgument if `options` is empty or `step_seconds` is not > 0.
  SplamPrediction(const EkfSlam& filter, const SlamBelief& belief,
                  std::vector<UnicycleControl> options, SafeRegion safe_region, Objective objective,
                  double step_seconds, SafetyLookahead safety = {});

  /// One robot.
  int robotCount() const { return 1; }
  /// The control options.
  std::span<const UnicycleControl> options(int) const { return options_; }
  /// The node of step k: the belief's pose and covariance.
  const Node& root() const { return root_; }
  /// The child of `parent` when the robot holds `joint[0]` for `hold_steps` steps: the covariance
  /// predicted and updated with every mapped feature in view after each step (eq. 24); false if
  /// a step's segment leaves the safe region.
  bool expand(const Node& parent, std::span<const UnicycleControl> joint, int hold_steps,
              Node* child) const;
  /// True if the robot can still keep clear of the zones after `node` (SafetyLookahead).
  bool viable(const Node& node) const { return escapes(node.pose, safety_.decisions); }
  /// The objective's score of value(node): higher is better.
  double score(const Node& node) const { return objective_.score(value(node)); }
  /// The objective's measure of the node's covariance (eq. 25).
  double value(const Node& node) const { return objective_.value(node.covariance); }
  /// The observations predicted along the path to `node`.
  int observations(const Node& node) const { return node.observations; }

  /// Rolls out a whole control sequence `controls[t][0]` from the root, one step per entry;
  /// nullopt if a step leaves the safe region.
  std::optional<Node> rollout(const std::vector<std::vector<UnicycleControl>>& controls) const;

  /// The objective plans are scored by.
  const Objective& objective() const { return objective_; }

 private:
  const EkfSlam& filter_;
  std::vector<Eigen::Vector2d> features_;
  std::vector<UnicycleControl> options_;
  SafeRegion safe_region_;
  Objective objective_;
  double step_seconds_;
  SafetyLookahead safety_;
  Node root_;
  double far_squared_ = 0.0;  ///< Squared distance beyond which no feature is visible [m^2].
  Eigen::Vector2d noise_variances_ = Eigen::Vector2d::Zero();  ///< Diagonal of R.

  /// Moves `pose` one noise-free step; false if the segment leaves the safe region.
  bool driveStep(const UnicycleControl& control, PlanarPose* pose) const;
  bool segmentClear(const PlanarPose& from, const PlanarPose& to) const;
  /// Covariance prediction with the motion Jacobians F1, F2 of the step (eq. 24).
  void predictInPlace(const Eigen::Matrix3d& F1, const Eigen::Matrix<double, 3, 2>& F2,
                      Eigen::MatrixXd* covariance) const;
  /// Covariance update for an observation of mapped feature `index` from `pose` (eq. 24).
  void updateInPlace(const PlanarPose& pose, int index, Eigen::MatrixXd* covariance) const;
  bool escapes(const PlanarPose& pose, int decisions_left) const;
};

}  // namespace igmpc
