// SPDX-License-Identifier: Apache-2.0
#include "igmpc/estimation/ekf_slam.h"

#include <Eigen/Cholesky>
#include <vector>

#include "igmpc/core/angles.h"

namespace igmpc {

int SlamBelief::featureIndex(TargetId id) const {
  for (std::size_t k = 0; k < features.size(); ++k) {
    if (features[k] == id) return static_cast<int>(k);
  }
  return -1;
}

EkfSlam::EkfSlam(const UnicycleModel& motion, const RangeBearingSensor& sensor)
    : motion_(motion), sensor_(sensor) {}

void EkfSlam::predictCovarianceInPlace(const PlanarPose& pose, const UnicycleControl& control,
                                       double dt, Eigen::MatrixXd* covariance) const {
  Eigen::Matrix3d F1;
  Eigen::Matrix<double, 3, 2> F2;
  motion_.propagate(pose, control, dt, Eigen::Vector2d::Zero(), &F1, &F2);
  Eigen::MatrixXd& P = *covariance;
  const int n = static_cast<int>(P.rows());
  const Eigen::Matrix3d Prr = P.topLeftCorner<3, 3>();
  P.topLeftCorner<3, 3>() =
      F1 * Prr * F1.transpose() + F2 * motion_.controlNoiseCovariance() * F2.transpose();
  if (n > 3) {
    const Eigen::MatrixXd Prm = F1 * P.topRightCorner(3, n - 3);
    P.topRightCorner(3, n - 3) = Prm;
    P.bottomLeftCorner(n - 3, 3) = Prm.transpose();
  }
}

SlamBelief EkfSlam::predict(const SlamBelief& belief, const UnicycleControl& control,
                            double dt) const {
  SlamBelief next = belief;
  predictCovarianceInPlace(belief.pose(), control, dt, &next.covariance);
  next.mean.head<3>() = motion_.propagate(belief.pose(), control, dt);
  return next;
}

void EkfSlam::updateCovarianceInPlace(const PlanarPose& pose, const Eigen::Vector2d& feature,
                                      int index, Eigen::MatrixXd* covariance) const {
  Eigen::Matrix<double, 2, 3> J_pose;
  Eigen::Matrix2d J_feature;
  sensor_.observe(pose, feature, &J_pose, &J_feature);
  const Eigen::Matrix2d R = sensor_.noiseCovariance();
  Eigen::MatrixXd& P = *covariance;
  const int n = static_cast<int>(P.rows());
  const int f = 3 + 2 * index;
  Eigen::VectorXd Ph(n);
  for (int row = 0; row < 2; ++row) {
    // P h for the sparse row h = [J_pose(row), 0 ..., J_feature(row), 0 ...].
    Ph.noalias() = P.leftCols<3>() * J_pose.row(row).transpose() +
                   P.middleCols<2>(f) * J_feature.row(row).transpose();
    const double s =
        J_pose.row(row).dot(Ph.head<3>()) + J_feature.row(row).dot(Ph.segment<2>(f)) + R(row, row);
    P.noalias() -= (Ph / s) * Ph.transpose();
  }
}

SlamBelief EkfSlam::update(const SlamBelief& belief,
                           std::span<const RangeBearingObservation> observations) const {
  std::vector<const RangeBearingObservation*> known;
  std::vector<const RangeBearingObservation*> fresh;
  for (const RangeBearingObservation& observation : observations) {
    (belief.featureIndex(observation.feature) >= 0 ? known : fresh).push_back(&observation);
  }
  SlamBelief next = belief;
  if (!known.empty()) {
    const int n = belief.rows();
    const int m = static_cast<int>(known.size());
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(2 * m, n);
    Eigen::VectorXd innovation(2 * m);
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(2 * m, 2 * m);
    for (int i = 0; i < m; ++i) {
      const int index = belief.featureIndex(known[i]->feature);
      Eigen::Matrix<double, 2, 3> J_pose;
      Eigen::Matrix2d J_feature;
      const Eigen::Vector2d predicted =
          sensor_.observe(belief.pose(), belief.feature(index), &J_pose, &J_feature);
      H.block<2, 3>(2 * i, 0) = J_pose;
      H.block<2, 2>(2 * i, 3 + 2 * index) = J_feature;
      innovation.segment<2>(2 * i) = known[i]->measurement - predicted;
      innovation(2 * i + 1) = wrapAngle(innovation(2 * i + 1));
      R.block<2, 2>(2 * i, 2 * i) = sensor_.noiseCovariance();
    }
    const Eigen::MatrixXd PHt = belief.covariance * H.transpose();
    const Eigen::MatrixXd S = H * PHt + R;
    const Eigen::LDLT<Eigen::MatrixXd> S_factor(S);
    const Eigen::MatrixXd K = S_factor.solve(PHt.transpose()).transpose();
    next.mean += K * innovation;
    next.mean(2) = wrapAngle(next.mean(2));
    next.covariance -= K * S * K.transpose();
    next.covariance = 0.5 * (next.covariance + next.covariance.transpose()).eval();
  }
  for (const RangeBearingObservation* observation : fresh) {
    // A new feature seen twice in one batch is mapped by its first observation; the others
    // update it, so the state never holds the same feature twice.
    next = next.featureIndex(observation->feature) >= 0 ? update(next, std::span(observation, 1))
                                                        : augment(next, *observation);
  }
  return next;
}

SlamBelief EkfSlam::augment(const SlamBelief& belief,
                            const RangeBearingObservation& observation) const {
  Eigen::Matrix<double, 2, 3> G_pose;
  Eigen::Matrix2d G_measurement;
  const Eigen::Vector2d feature =
      sensor_.inverse(belief.pose(), observation.measurement, &G_pose, &G_measurement);
  const int n = belief.rows();
  SlamBelief next;
  next.features = belief.features;
  next.features.push_back(observation.feature);
  next.mean.resize(n + 2);
  next.mean << belief.mean, feature;
  next.covariance.resize(n + 2, n + 2);
  next.covariance.topLeftCorner(n, n) = belief.covariance;
  const Eigen::MatrixXd cross = G_pose * belief.covariance.topRows<3>();  // 2 x n
  next.covariance.bottomLeftCorner(2, n) = cross;
  next.covariance.topRightCorner(n, 2) = cross.transpose();
  next.covariance.bottomRightCorner<2, 2>() =
      G_pose * belief.covariance.topLeftCorner<3, 3>() * G_pose.transpose() +
      G_measurement * sensor_.noiseCovariance() * G_measurement.transpose();
  return next;
}

}  // namespace igmpc
