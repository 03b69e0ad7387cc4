// SPDX-License-Identifier: Apache-2.0
#include "igmpc/models/uav_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "igmpc/core/angles.h"
#include "igmpc/core/error.h"

namespace igmpc {
namespace {

UavPose startPose() {
  UavPose pose;
  pose.x = 120.0;
  pose.y = -40.0;
  pose.altitude = 300.0;
  pose.heading = 0.7;
  pose.roll = 0.0;
  return pose;
}

TEST(UavModel, ZeroRollFliesStraightAtConstantSpeed) {
  const UavModel model(UavParameters{});
  const UavPose start = startPose();
  const double dt = 2.5;
  const UavPose next = model.propagate(start, 0.0, dt);
  const double distance = model.parameters().speed * dt;
  EXPECT_NEAR(next.x, start.x + distance * std::cos(start.heading), 1e-9);
  EXPECT_NEAR(next.y, start.y + distance * std::sin(start.heading), 1e-9);
  EXPECT_DOUBLE_EQ(next.heading, start.heading);
  EXPECT_DOUBLE_EQ(next.altitude, start.altitude);
  EXPECT_DOUBLE_EQ(next.roll, 0.0);
}

TEST(UavModel, FullCircleOfRadiusVSquaredOverGTanRollReturnsToTheStart) {
  const UavModel model(UavParameters{});
  const UavPose start = startPose();
  const double roll = 0.4;
  const double speed = model.parameters().speed;
  const double radius = speed * speed / (kGravity * std::tan(roll));
  const double period = 2.0 * kPi * radius / speed;

  const UavPose after_circle = model.propagate(start, roll, period);
  EXPECT_NEAR(after_circle.x, start.x, 1e-8);
  EXPECT_NEAR(after_circle.y, start.y, 1e-8);
  EXPECT_NEAR(wrapAngle(after_circle.heading - start.heading), 0.0, 1e-12);

  // Positive roll turns left: the centre lies to the left of the initial track, and every point
  // of the circle is one radius from it.
  const Eigen::Vector2d left(-std::sin(start.heading), std::cos(start.heading));
  const Eigen::Vector2d centre = Eigen::Vector2d(start.x, start.y) + radius * left;
  for (double fraction : {0.1, 0.25, 0.5, 0.8}) {
    const UavPose on_circle = model.propagate(start, roll, fraction * period);
    EXPECT_NEAR((Eigen::Vector2d(on_circle.x, on_circle.y) - centre).norm(), radius, 1e-8);
    EXPECT_NEAR(wrapAngle(on_circle.heading - start.heading - 2.0 * kPi * fraction), 0.0, 1e-12);
  }
  const UavPose half = model.propagate(start, roll, 0.5 * period);
  EXPECT_NEAR((Eigen::Vector2d(half.x, half.y) - Eigen::Vector2d(start.x, start.y)).norm(),
              2.0 * radius, 1e-8);
}

TEST(UavModel, TwoHalfStepsEqualOneStep) {
  const UavModel model(UavParameters{});
  for (double roll : {-0.5, -0.2, -1e-9, 0.0, 1e-9, 0.1, 0.5}) {
    const UavPose start = startPose();
    const UavPose whole = model.propagate(start, roll, 3.0);
    const UavPose halves = model.propagate(model.propagate(start, roll, 1.5), roll, 1.5);
    EXPECT_NEAR(halves.x, whole.x, 1e-9) << "roll " << roll;
    EXPECT_NEAR(halves.y, whole.y, 1e-9) << "roll " << roll;
    EXPECT_NEAR(wrapAngle(halves.heading - whole.heading), 0.0, 1e-12) << "roll " << roll;
  }
}

TEST(UavModel, PropagatedPoseCarriesTheCommandedRollAndAWrappedHeading) {
  const UavModel model(UavParameters{});
  UavPose start = startPose();
  start.heading = 3.1;
  const UavPose next = model.propagate(start, 0.5, 4.0);
  EXPECT_DOUBLE_EQ(next.roll, 0.5);
  EXPECT_GT(next.heading, -kPi);
  EXPECT_LE(next.heading, kPi);
  EXPECT_NEAR(wrapAngle(next.heading - start.heading - model.turnRate(0.5) * 4.0), 0.0, 1e-12);
}

TEST(UavModel, PositiveRollGivesAPositiveTurnRateOfGTanRollOverV) {
  const UavModel model(UavParameters{});
  EXPECT_NEAR(model.turnRate(0.3), kGravity * std::tan(0.3) / model.parameters().speed, 1e-15);
  EXPECT_GT(model.turnRate(0.3), 0.0);
  EXPECT_LT(model.turnRate(-0.3), 0.0);
  EXPECT_DOUBLE_EQ(model.turnRate(0.0), 0.0);
}

TEST(UavModel, AdmissibleRespectsTheBankLimit) {
  UavParameters parameters;
  parameters.bank_limit = 0.5;
  const UavModel model(parameters);
  const UavPose pose = startPose();
  EXPECT_TRUE(model.admissible(pose, 0.5));
  EXPECT_TRUE(model.admissible(pose, -0.5));
  EXPECT_TRUE(model.admissible(pose, 0.0));
  EXPECT_FALSE(model.admissible(pose, 0.5 + 1e-6));
  EXPECT_FALSE(model.admissible(pose, -0.5 - 1e-6));
}

TEST(UavModel, AdmissibleRespectsTheRollRateLimitFromTheCurrentRoll) {
  UavParameters parameters;
  parameters.bank_limit = 0.5;
  parameters.roll_rate_limit = 0.2;
  const UavModel model(parameters);
  UavPose pose = startPose();
  pose.roll = 0.1;
  EXPECT_TRUE(model.admissible(pose, 0.3));
  EXPECT_TRUE(model.admissible(pose, -0.1));
  EXPECT_FALSE(model.admissible(pose, 0.3 + 1e-6));
  EXPECT_FALSE(model.admissible(pose, -0.1 - 1e-6));
  // Both limits apply: 0.55 is within the rate limit from 0.4 but beyond the bank limit.
  pose.roll = 0.4;
  EXPECT_FALSE(model.admissible(pose, 0.55));
}

TEST(UavModel, WithoutARollRateLimitAnyRollWithinTheBankLimitIsAdmissible) {
  const UavModel model(UavParameters{});
  UavPose pose = startPose();
  pose.roll = -model.parameters().bank_limit;
  EXPECT_TRUE(model.admissible(pose, model.parameters().bank_limit));
}

TEST(UavModel, RejectsInvalidParameters) {
  UavParameters no_speed;
  no_speed.speed = 0.0;
  EXPECT_THROW(UavModel{no_speed}, InvalidArgument);
  UavParameters vertical_bank;
  vertical_bank.bank_limit = kPi / 2.0;
  EXPECT_THROW(UavModel{vertical_bank}, InvalidArgument);
  UavParameters no_roll_rate;
  no_roll_rate.roll_rate_limit = 0.0;
  EXPECT_THROW(UavModel{no_roll_rate}, InvalidArgument);
}

}  // namespace
}  // namespace igmpc
