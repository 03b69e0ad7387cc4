// SPDX-License-Identifier: Apache-2.0
#include "igmpc/planning/splam_prediction.h"

#include <array>

#include "igmpc/core/error.h"

namespace igmpc {

SplamPrediction::SplamPrediction(const EkfSlam& filter, const SlamBelief& belief,
                                 std::vector<UnicycleControl> options, SafeRegion safe_region,
                                 Objective objective, double step_seconds, SafetyLookahead safety)
    : filter_(filter),
      options_(std::move(options)),
      safe_region_(std::move(safe_region)),
      objective_(objective),
      step_seconds_(step_seconds),
      safety_(safety) {
  if (options_.empty()) throw InvalidArgument("SplamPrediction: no control options");
  if (!(step_seconds > 0.0)) throw InvalidArgument("SplamPrediction: step_seconds > 0");
  for (std::size_t k = 0; k < belief.features.size(); ++k) {
    features_.push_back(belief.feature(static_cast<int>(k)));
  }
  root_.pose = belief.pose();
  root_.covariance = belief.covariance;
  const double range = filter.sensor().parameters().max_range;
  far_squared_ = range * range * (1.0 + 1e-9);
  noise_variances_ = filter.sensor().noiseCovariance().diagonal();
}

namespace {

/// Per-thread scratch for the update (the search may expand on several threads): sized once.
Eigen::VectorXd& scratchVector(int which, Eigen::Index rows) {
  thread_local std::array<Eigen::VectorXd, 2> vectors;
  Eigen::VectorXd& vector = vectors[which];
  if (vector.size() != rows) vector.resize(rows);
  return vector;
}

}  // namespace

bool SplamPrediction::expand(const Node& parent, std::span<const UnicycleControl> joint,
                             int hold_steps, Node* child) const {
  child->pose = parent.pose;
  child->covariance = parent.covariance;
  child->observations = parent.observations;
  const UnicycleControl& control = joint[0];
  Eigen::Matrix3d F1;
  Eigen::Matrix<double, 3, 2> F2;
  for (int step = 0; step < hold_steps; ++step) {
    // One propagation gives the next pose and the Jacobians of the prediction (eq. 24).
    const PlanarPose next = filter_.motion().propagate(child->pose, control, step_seconds_,
                                                       Eigen::Vector2d::Zero(), &F1, &F2);
    if (!segmentClear(child->pose, next)) return false;
    predictInPlace(F1, F2, &child->covariance);
    child->pose = next;
    for (std::size_t k = 0; k < features_.size(); ++k) {
      // Out of range is decided without the sensor's atan2.
      if ((features_[k] - next.head<2>()).squaredNorm() > far_squared_) continue;
      if (!filter_.sensor().visible(next, features_[k])) continue;
      updateInPlace(next, static_cast<int>(k), &child->covariance);
      ++child->observations;
    }
  }
  return true;
}

void SplamPrediction::predictInPlace(const Eigen::Matrix3d& F1,
                                     const Eigen::Matrix<double, 3, 2>& F2,
                                     Eigen::MatrixXd* covariance) const {
  // Only the robot rows and columns change (EkfSlam::predictCovarianceInPlace), here without a
  // temporary: column by column, mirrored into the robot rows.
  Eigen::MatrixXd& P = *covariance;
  const Eigen::Index n = P.rows();
  const Eigen::Matrix3d Prr = P.topLeftCorner<3, 3>();
  P.topLeftCorner<3, 3>() =
      F1 * Prr * F1.transpose() + F2 * filter_.motion().controlNoiseCovariance() * F2.transpose();
  for (Eigen::Index c = 3; c < n; ++c) {
    const Eigen::Vector3d cross = F1 * P.block<3, 1>(0, c);
    P.block<3, 1>(0, c) = cross;
    P.block<1, 3>(c, 0) = cross.transpose();
  }
}

void SplamPrediction::updateInPlace(const PlanarPose& pose, int index,
                                    Eigen::MatrixXd* covariance) const {
  // EkfSlam::updateCovarianceInPlace with the scratch vectors reused: P h needs only the robot
  // columns and the feature's two (h is zero elsewhere), the range and bearing rows one after
  // the other (R is diagonal).
  Eigen::Matrix<double, 2, 3> J_pose;
  Eigen::Matrix2d J_feature;
  filter_.sensor().observe(pose, features_[index], &J_pose, &J_feature);
  Eigen::MatrixXd& P = *covariance;
  const Eigen::Index n = P.rows();
  const int f = 3 + 2 * index;
  Eigen::VectorXd& Ph = scratchVector(0, n);
  Eigen::VectorXd& gain = scratchVector(1, n);
  for (int row = 0; row < 2; ++row) {
    Ph.noalias() = P.leftCols<3>() * J_pose.row(row).transpose();
    Ph.noalias() += P.middleCols<2>(f) * J_feature.row(row).transpose();
    const double innovation = J_pose.row(row).dot(Ph.head<3>()) +
                              J_feature.row(row).dot(Ph.segment<2>(f)) + noise_variances_(row);
    gain = Ph / innovation;
    P.noalias() -= gain * Ph.transpose();
  }
}

bool SplamPrediction::segmentClear(const PlanarPose& from, const PlanarPose& to) const {
  const std::array<Eigen::Vector2d, 2> segment{from.head<2>(), to.head<2>()};
  return safe_region_.containsPath(segment);
}

bool SplamPrediction::driveStep(const UnicycleControl& control, PlanarPose* pose) const {
  const PlanarPose next = filter_.motion().propagate(*pose, control, step_seconds_);
  if (!segmentClear(*pose, next)) return false;
  *pose = next;
  return true;
}

bool SplamPrediction::escapes(const PlanarPose& pose, int decisions_left) const {
  if (decisions_left == 0) return true;
  for (const UnicycleControl& control : options_) {
    PlanarPose next = pose;
    bool clear = true;
    for (int step = 0; step < safety_.hold_steps && clear; ++step)
      clear = driveStep(control, &next);
    if (clear && escapes(next, decisions_left - 1)) return true;
  }
  return false;
}

std::optional<SplamPrediction::Node> SplamPrediction::rollout(
    const std::vector<std::vector<UnicycleControl>>& controls) const {
  Node node = root_;
  Node next;
  for (const std::vector<UnicycleControl>& joint : controls) {
    if (!expand(node, joint, 1, &next)) return std::nullopt;
    std::swap(node, next);
  }
  return node;
}

}  // namespace igmpc
