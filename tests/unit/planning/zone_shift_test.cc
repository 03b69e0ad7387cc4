// SPDX-License-Identifier: Apache-2.0
// nextUpdateShiftStddev bounds how far the next update moves a zone; the planner widens zones by
// it. Checked against Monte Carlo updates of the information filter.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <random>

#include "igmpc/core/angles.h"
#include "igmpc/estimation/information_filter.h"
#include "igmpc/planning/zone_shift.h"

namespace igmpc {
namespace {

PlanningUav paperUav() {
  UavParameters parameters;
  parameters.speed = 30.0;
  parameters.bank_limit = degreesToRadians(45.0);
  parameters.roll_rate_limit = degreesToRadians(60.0);
  CameraParameters camera;
  camera.half_field_of_view = degreesToRadians(15.0);
  camera.bearing_stddev = degreesToRadians(1.5);
  camera.elevation_stddev = degreesToRadians(1.5);
  return {UavModel(parameters),
          BearingElevationCamera(camera),
          {0.0, degreesToRadians(-30.0), degreesToRadians(30.0)}};
}

GeolocationBelief targetWithPrior(const Eigen::Vector3d& estimate, double horizontal,
                                  double vertical) {
  TargetBelief target;
  target.id = TargetId(0);
  target.estimate = estimate;
  target.information = Eigen::Vector3d(1 / (horizontal * horizontal), 1 / (horizontal * horizontal),
                                       1 / (vertical * vertical))
                           .asDiagonal();
  GeolocationBelief belief;
  belief.insert(target);
  return belief;
}

TEST(NextUpdateShift, IsZeroForATargetNoUavCanSeeNextStep) {
  const PlanningUav uav = paperUav();
  const UavPose pose{0.0, 0.0, 400.0, 0.0, 0.0};
  const GeolocationBelief belief = targetWithPrior({5000.0, 0.0, 0.0}, 15.0, 5.0);
  const std::vector<double> shift = nextUpdateShiftStddev({uav}, {pose}, belief, 1.5);
  ASSERT_EQ(shift.size(), 1u);
  EXPECT_EQ(shift[0], 0.0);
}

// The estimate's shift under real updates (truth drawn from the belief, noisy measurements from
// the roll the UAV actually flies) stays within the bound: its largest horizontal standard
// deviation is at most the bound, and |dx| exceeds 3 bounds in at most the chi-square share.
TEST(NextUpdateShift, BoundsTheShiftOfMonteCarloUpdates) {
  const PlanningUav uav = paperUav();
  const UavPose pose{-40.0, 0.0, 400.0, 0.0, 0.0};  // the target is ahead, under the camera
  const Eigen::Vector3d estimate(0.0, 0.0, 0.0);
  const GeolocationBelief belief = targetWithPrior(estimate, 15.0, 5.0);
  const double bound = nextUpdateShiftStddev({uav}, {pose}, belief, 1.5)[0];
  ASSERT_GT(bound, 1.0);
  ASSERT_LT(bound, 15.0);  // never more than the prior's own spread

  std::mt19937_64 random(7);
  std::normal_distribution<double> normal;
  const TargetBelief& prior = belief.targets()[0];
  const Eigen::Matrix3d prior_covariance = prior.covariance();
  const Eigen::Matrix3d root = prior_covariance.llt().matrixL();
  int rolls_checked = 0;
  for (double roll : uav.roll_options) {
    const UavPose next = uav.model.propagate(pose, roll, 1.5);
    if (!uav.camera.visible(next, estimate)) continue;
    ++rolls_checked;
    Eigen::Matrix2d shift_covariance = Eigen::Matrix2d::Zero();
    int beyond = 0;
    constexpr int kDraws = 4000;
    for (int draw = 0; draw < kDraws; ++draw) {
      const Eigen::Vector3d truth =
          estimate + root * Eigen::Vector3d(normal(random), normal(random), normal(random));
      Eigen::Vector2d measurement = uav.camera.observe(next, truth);
      measurement(0) += uav.camera.parameters().bearing_stddev * normal(random);
      measurement(1) += uav.camera.parameters().elevation_stddev * normal(random);
      const InformationContribution contribution =
          InformationFilter::contribution(uav.camera, RobotId(0), 1, next, prior, measurement);
      const GeolocationBelief updated = InformationFilter::fuse(belief, {&contribution, 1});
      const Eigen::Vector2d dx = (updated.targets()[0].estimate - estimate).head<2>();
      shift_covariance += dx * dx.transpose() / kDraws;
      beyond += dx.norm() > 3.0 * bound ? 1 : 0;
    }
    const double largest =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(shift_covariance).eigenvalues().maxCoeff();
    EXPECT_LE(std::sqrt(largest), bound * 1.05) << "roll " << roll;
    // The identity the bound rests on: the shift's covariance is the covariance the update
    // removes, P - (I + H^T R^-1 H)^-1 (within the Monte Carlo error of 4000 draws).
    const Eigen::Matrix3d removed =
        prior_covariance -
        (prior.information + InformationFilter::predictedInformation(uav.camera, next, estimate))
            .inverse();
    const double predicted =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(removed.topLeftCorner<2, 2>())
            .eigenvalues()
            .maxCoeff();
    EXPECT_NEAR(largest / predicted, 1.0, 0.1) << "roll " << roll;
    EXPECT_LE(beyond, static_cast<int>(0.011 * kDraws) + 10) << "roll " << roll;
  }
}

TEST(WidenedForNextUpdate, WidensEachZoneByItsShiftButNeverOverAUav) {
  NoGoZone near{TargetId(0), {0.0, 0.0}, 50.0};
  NoGoZone far{TargetId(1), {1000.0, 0.0}, 50.0};
  const SafeRegion region(WorkingArea{}, {near, far});
  const UavPose uav{70.0, 0.0, 400.0, 0.0, 0.0};  // 20 m outside the first zone
  const SafeRegion widened = widenedForNextUpdate(region, {10.0, 10.0}, 3.0, {uav});
  // The first would reach 80 m, over the UAV: it stops just short of it.
  EXPECT_LT(widened.zones()[0].radius, 70.0);
  EXPECT_GT(widened.zones()[0].radius, 69.99);
  EXPECT_DOUBLE_EQ(widened.zones()[1].radius, 80.0);
  // A UAV already inside a zone does not shrink it.
  const UavPose inside{10.0, 0.0, 400.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(widenedForNextUpdate(region, {10.0, 0.0}, 3.0, {inside}).zones()[0].radius,
                   80.0);
}

}  // namespace
}  // namespace igmpc
