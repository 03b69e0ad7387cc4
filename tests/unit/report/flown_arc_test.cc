// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/flown_arc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "igmpc/core/error.h"
#include "igmpc/models/uav_model.h"

namespace igmpc::report {
namespace {

constexpr double kSpeed = 30.0;       // [m/s]
constexpr double kStepSeconds = 1.5;  // [s]
constexpr double kGravity = 9.80665;  // [m/s^2], as integrateCoordinatedTurn

// The pose (x, y, altitude, heading, roll) after `seconds` of the turn at `roll` from `pose`.
std::vector<double> turned(const std::vector<double>& pose, double roll, double seconds) {
  double x = 0.0, y = 0.0, heading = 0.0;
  integrateCoordinatedTurn(pose[0], pose[1], pose[3], roll, kSpeed, seconds, &x, &y, &heading);
  return {x, y, pose[2], heading, roll};
}

TEST(FlownArc, FollowsTheCoordinatedTurnTheModelFliesThroughBothPoses) {
  for (double roll : {0.5236, -0.5236, 0.2, -0.05}) {
    const std::vector<double> pose{-250.0, -120.0, 100.0, 0.7, 0.0};
    const std::vector<double> next = turned(pose, roll, kStepSeconds);
    const FlownArc arc = FlownArc::between(pose, next);
    EXPECT_EQ(arc.pointAt(0.0), Eigen::Vector2d(pose[0], pose[1])) << roll;
    EXPECT_EQ(arc.pointAt(1.0), Eigen::Vector2d(next[0], next[1])) << roll;
    for (double fraction : {0.125, 0.25, 0.5, 0.75, 0.9}) {
      const std::vector<double> expected = turned(pose, roll, fraction * kStepSeconds);
      EXPECT_NEAR(arc.pointAt(fraction).x(), expected[0], 1e-9) << roll << " " << fraction;
      EXPECT_NEAR(arc.pointAt(fraction).y(), expected[1], 1e-9) << roll << " " << fraction;
    }
    // The turn's radius V / psi_dot = V^2 / (g tan roll), and it leaves along the heading.
    EXPECT_NEAR(arc.radius(), kSpeed * kSpeed / (kGravity * std::abs(std::tan(roll))), 1e-6)
        << roll;
    EXPECT_NEAR(arc.startHeading(), pose[3], 1e-12) << roll;
    EXPECT_EQ(arc.swept > 0.0, roll > 0.0) << roll;
  }
}

TEST(FlownArc, HeadingsWrappedAcrossPiStillGiveTheShortTurn) {
  const std::vector<double> pose{0.0, 0.0, 100.0, std::numbers::pi - 0.1, 0.0};
  std::vector<double> next = turned(pose, 0.5236, kStepSeconds);
  next[3] -= 2.0 * std::numbers::pi;  // as UavModel::propagate wraps it
  const FlownArc arc = FlownArc::between(pose, next);
  EXPECT_GT(arc.swept, 0.0);
  EXPECT_LT(arc.swept, 0.5);
  const std::vector<double> half = turned(pose, 0.5236, kStepSeconds / 2.0);
  EXPECT_NEAR(arc.pointAt(0.5).x(), half[0], 1e-9);
  EXPECT_NEAR(arc.pointAt(0.5).y(), half[1], 1e-9);
}

TEST(FlownArc, AStepAtZeroRollIsStraight) {
  const std::vector<double> pose{10.0, 20.0, 100.0, 0.3, 0.0};
  const FlownArc arc = FlownArc::between(pose, turned(pose, 0.0, kStepSeconds));
  EXPECT_TRUE(std::isinf(arc.radius()));
  EXPECT_NEAR((arc.pointAt(0.5) - (arc.start + arc.end) / 2.0).norm(), 0.0, 1e-12);
}

TEST(FlownArc, ArcsSkipNonFinitePosesAndShortPosesAreRejected) {
  const std::vector<std::vector<double>> poses{{0.0, 0.0, 100.0, 0.0, 0.0},
                                               {45.0, 0.0, 100.0, 0.0, 0.0},
                                               {std::nan(""), 0.0, 100.0, 0.0, 0.0},
                                               {90.0, 0.0, 100.0, 0.0, 0.0},
                                               {135.0, 0.0, 100.0, 0.0, 0.0}};
  const std::vector<FlownArc> arcs = flownArcs(poses);
  ASSERT_EQ(arcs.size(), 2u);
  EXPECT_EQ(arcs[1].start, Eigen::Vector2d(90.0, 0.0));
  EXPECT_THROW(FlownArc::between({0.0, 0.0, 1.0}, poses[0]), InvalidArgument);
}

}  // namespace
}  // namespace igmpc::report
