// SPDX-License-Identifier: Apache-2.0
#include "igmpc/models/unicycle_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "igmpc/core/angles.h"
#include "igmpc/core/error.h"

namespace igmpc {
namespace {

TEST(UnicycleModel, TakesOneForwardEulerStepWithTheNoisyControls) {
  const UnicycleModel model(Eigen::Matrix2d::Identity() * 0.01);
  const PlanarPose pose(1.0, -2.0, 0.3);
  const UnicycleControl control{0.5, 0.2};
  const Eigen::Vector2d noise(0.05, -0.1);
  const double dt = 0.4;
  const PlanarPose next = model.propagate(pose, control, dt, noise);
  EXPECT_NEAR(next(0), 1.0 + 0.55 * dt * std::cos(0.3), 1e-15);
  EXPECT_NEAR(next(1), -2.0 + 0.55 * dt * std::sin(0.3), 1e-15);
  EXPECT_NEAR(next(2), 0.3 + 0.1 * dt, 1e-15);
}

TEST(UnicycleModel, WrapsTheHeading) {
  const UnicycleModel model(Eigen::Matrix2d::Identity() * 0.01);
  const PlanarPose next = model.propagate(PlanarPose(0.0, 0.0, 3.1), {0.0, 1.0}, 0.5);
  EXPECT_NEAR(next(2), 3.6 - 2.0 * kPi, 1e-12);
}

TEST(UnicycleModel, RejectsNegativeOrNonFiniteNoise) {
  EXPECT_THROW(UnicycleModel(Eigen::Vector2d(-1.0, 1.0).asDiagonal()), InvalidArgument);
  Eigen::Matrix2d infinite = Eigen::Matrix2d::Identity();
  infinite(0, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(UnicycleModel{infinite}, InvalidArgument);
}

}  // namespace
}  // namespace igmpc
