// SPDX-License-Identifier: Apache-2.0
// ConstraintAudit: every executed step is judged against the constraints it was planned with, and
// what broke them is told apart: a choice, a start inside a zone, or a zone that jumped.
#include <gtest/gtest.h>

#include "igmpc/core/angles.h"
#include "igmpc/mission/constraint_audit.h"

namespace igmpc {
namespace {

UavModel model() {
  UavParameters parameters;
  parameters.speed = 30.0;
  parameters.bank_limit = degreesToRadians(45.0);
  parameters.roll_rate_limit = degreesToRadians(60.0);
  return UavModel(parameters);
}

ConstraintAudit audit() { return ConstraintAudit({RobotId(3)}, {model()}, 1.5); }

SafeRegion regionWith(std::vector<NoGoZone> zones) {
  WorkingArea area;
  area.min_corner = {-1000.0, -1000.0};
  area.max_corner = {1000.0, 1000.0};
  return SafeRegion(area, std::move(zones));
}

const UavPose kStart{0.0, 0.0, 400.0, 0.0, 0.0};  // flying east at 30 m/s, 45 m a step

TEST(ConstraintAudit, ClearStepHasNoEvent) {
  ConstraintAudit checker = audit();
  EXPECT_TRUE(
      checker.audit(0, {kStart}, {0.0}, regionWith({{TargetId(0), {0.0, 300.0}, 50.0}})).empty());
  EXPECT_EQ(checker.violatingSteps(), 0);
}

TEST(ConstraintAudit, EnteringAZoneATurnWouldHaveMissedIsAvoidable) {
  ConstraintAudit checker = audit();
  // A small zone 40 m ahead, 5 m to the right: level flight crosses it, a left turn at the
  // bank limit passes beside it.
  const auto events =
      checker.audit(0, {kStart}, {0.0}, regionWith({{TargetId(0), {40.0, -5.0}, 10.0}}));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].cause, ViolationCause::kAvoidable);
  EXPECT_EQ(events[0].robot, RobotId(3));
  ASSERT_TRUE(events[0].target.has_value());
  EXPECT_EQ(*events[0].target, TargetId(0));
  EXPECT_GT(events[0].depth, 0.0);
  EXPECT_EQ(checker.counts().avoidable, 1);
}

TEST(ConstraintAudit, StartingInsideAZoneIsCountedAsSuchUntilTheUavLeavesIt) {
  ConstraintAudit checker = audit();
  const SafeRegion region = regionWith({{TargetId(0), {-20.0, 0.0}, 100.0}});
  // Inside at step 0 (20 m from the centre) and at step 1 (65 m), flying away from the centre:
  // start inside, twice.
  UavPose pose = kStart;
  for (int step = 0; step < 2; ++step) {
    const auto events = checker.audit(step, {pose}, {0.0}, region);
    ASSERT_EQ(events.size(), 1u) << "step " << step;
    EXPECT_EQ(events[0].cause, ViolationCause::kStartInside);
    pose = model().propagate(pose, 0.0, 1.5);
  }
  EXPECT_EQ(checker.counts().start_inside, 2);
}

TEST(ConstraintAudit, GoingDeeperWhenItCouldHaveGoneOutIsAvoidable) {
  ConstraintAudit checker = audit();
  // Inside at step 0, 50 m from a centre ahead on the right: level flight ends 43 m from it,
  // a left turn at the bank limit 62 m.
  const auto events =
      checker.audit(0, {kStart}, {0.0}, regionWith({{TargetId(0), {30.0, -40.0}, 80.0}}));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].cause, ViolationCause::kAvoidable);
}

TEST(ConstraintAudit, AZoneThatJumpsOverTheUavIsAnEstimateJump) {
  ConstraintAudit checker = audit();
  // Step 0: the zone is far away. Step 1: an update moved it over the UAV.
  UavPose pose = kStart;
  EXPECT_TRUE(
      checker.audit(0, {pose}, {0.0}, regionWith({{TargetId(0), {500.0, 500.0}, 50.0}})).empty());
  pose = model().propagate(pose, 0.0, 1.5);
  const auto events =
      checker.audit(1, {pose}, {0.0}, regionWith({{TargetId(0), {40.0, 0.0}, 50.0}}));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].cause, ViolationCause::kEstimateJump);
  EXPECT_EQ(checker.counts().estimate_jump, 1);
}

TEST(ConstraintAudit, AZoneNoRollEscapesWithoutAJumpIsAvoidable) {
  ConstraintAudit checker = audit();
  // The same zone wall every step, so nothing moved: being boxed in is an earlier choice. A
  // zone spanning the whole way ahead: every admissible roll enters it.
  const SafeRegion wall = regionWith({{TargetId(0), {40.0 + 400.0, 0.0}, 400.0}});
  UavPose pose{-200.0, 0.0, 400.0, 0.0, 0.0};
  for (int step = 0; step < ConstraintAudit::kJumpMemory + 4; ++step) {
    checker.audit(step, {pose}, {0.0}, wall);
    pose = model().propagate(pose, 0.0, 1.5);
  }
  EXPECT_GT(checker.counts().avoidable, 0);
  EXPECT_EQ(checker.counts().estimate_jump, 0);
}

TEST(ConstraintAudit, AnEntryNoRollOfTheFirstStepAvoidsIsTheStarts) {
  ConstraintAudit checker = audit();
  // The wall of the test above 40 m ahead of the start: no earlier choice put the UAV there.
  const SafeRegion wall = regionWith({{TargetId(0), {40.0 + 400.0, 0.0}, 400.0}});
  const auto events = checker.audit(0, {kStart}, {0.0}, wall);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].cause, ViolationCause::kStartInside);
  EXPECT_EQ(checker.counts().start_inside, 1);
  EXPECT_EQ(checker.counts().avoidable, 0);
}

TEST(ConstraintAudit, LeavingTheAreaIsCounted) {
  ConstraintAudit checker = audit();
  const UavPose edge{990.0, 0.0, 400.0, 0.0, 0.0};
  const auto events = checker.audit(0, {edge}, {0.0}, regionWith({}));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_FALSE(events[0].target.has_value());
  EXPECT_NEAR(events[0].depth, 35.0, 1e-6);
  EXPECT_EQ(checker.counts().area, 1);
  EXPECT_EQ(checker.violatingSteps(), 1);
}

}  // namespace
}  // namespace igmpc
