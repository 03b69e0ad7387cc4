// SPDX-License-Identifier: Apache-2.0
#include "igmpc/viewer/mission_view.h"

#include <gtest/gtest.h>

#include "igmpc/viewer/view_json.h"

namespace igmpc::viewer {
namespace {

MissionLayout twoUavs() {
  MissionLayout layout;
  layout.scenario = "test";
  layout.steps = 3;
  layout.step_seconds = 1.5;
  layout.uavs = {RobotId(0), RobotId(1)};
  layout.targets = {TargetId(0)};
  return layout;
}

EstimateAtStep estimateAt(int step, bool with_covariance) {
  EstimateAtStep estimate;
  estimate.step = step;
  TargetView target{TargetId(0), {10.0, 20.0, 0.0}, std::nullopt};
  if (with_covariance) target.covariance = Eigen::Vector3d(4.0, 1.0, 1.0).asDiagonal();
  estimate.targets.push_back(target);
  estimate.zones.push_back(NoGoZone{TargetId(0), {10.0, 20.0}, 25.0});
  estimate.objective_name = "min_eig(information)";
  estimate.objective_value = 0.25 * step;
  return estimate;
}

TEST(MissionView, AStepCompletesOnceEveryPoseAndTheEstimateAreKnown) {
  MissionView view(twoUavs());
  view.setPose(RobotId(0), 0, UavPose{1, 2, 100, 0, 0});
  view.setEstimate(estimateAt(0, true));
  EXPECT_TRUE(view.takeCompletedSteps().empty()) << "robot 1's pose of step 0 is missing";
  view.setPose(RobotId(1), 0, UavPose{3, 4, 100, 0, 0});
  EXPECT_EQ(view.takeCompletedSteps(), std::vector<int>{0});
  EXPECT_TRUE(view.takeCompletedSteps().empty()) << "a step is reported once";
  // Out of order: the estimate of step 1 before its poses, step 2's poses before step 1's.
  view.setEstimate(estimateAt(1, true));
  view.setPose(RobotId(0), 2, UavPose{});
  view.setPose(RobotId(1), 2, UavPose{});
  view.setPose(RobotId(0), 1, UavPose{});
  EXPECT_TRUE(view.takeCompletedSteps().empty());
  view.setPose(RobotId(1), 1, UavPose{});
  view.setEstimate(estimateAt(2, true));
  EXPECT_EQ(view.takeCompletedSteps(), (std::vector<int>{1, 2}));
  EXPECT_EQ(view.latestPoseStep(), 2);
}

TEST(MissionView, UnknownRobotsAreIgnored) {
  MissionView view(twoUavs());
  const std::uint64_t before = view.version();
  view.setPose(RobotId(5), 0, UavPose{});
  view.noteCommand(RobotId(5), 0, true);
  EXPECT_EQ(view.version(), before);
  EXPECT_TRUE(view.poses(RobotId(5)).empty());
}

TEST(MissionView, PlansOfAStepCompleteWhenEveryUavHasOneAndOlderPlansDoNotReplaceNewer) {
  MissionView view(twoUavs());
  view.setPlan(PlanView{RobotId(0), 2, {0.1}, {}});
  EXPECT_TRUE(view.takeCompletedPlanSteps().empty());
  view.setPlan(PlanView{RobotId(1), 2, {0.2}, {}});
  EXPECT_EQ(view.takeCompletedPlanSteps(), std::vector<int>{2});
  view.setPlan(PlanView{RobotId(0), 1, {0.3}, {}});  // late
  EXPECT_EQ(view.plans().at(RobotId(0)).step, 2);
}

TEST(MissionView, HeartbeatsAndCommandsMakeTheHealthTable) {
  MissionView view(twoUavs());
  runtime::HeartbeatSample agent;
  agent.role = runtime::Role::kAgent;
  agent.robot = RobotId(1);
  agent.step = 4;
  agent.state = runtime::NodeState::kRunning;
  agent.connected = true;
  runtime::HeartbeatSample simulator;
  simulator.role = runtime::Role::kSimulator;
  view.noteHeartbeat(agent, 10.0);
  view.noteHeartbeat(simulator, 10.5);
  view.noteHeartbeat(agent, 11.0);
  view.noteCommand(RobotId(1), 3, true);
  view.noteCommand(RobotId(1), 4, false);
  const nlohmann::json health = healthJson(view, 12.0);
  ASSERT_EQ(health["processes"].size(), 2u);
  EXPECT_EQ(health["processes"][0]["role"], "simulator");  // by role, then robot
  EXPECT_TRUE(health["processes"][0]["robot"].is_null());
  EXPECT_EQ(health["processes"][1]["role"], "agent");
  EXPECT_EQ(health["processes"][1]["robot"], 1);
  EXPECT_EQ(health["processes"][1]["state"], "running");
  EXPECT_EQ(health["processes"][1]["heartbeats"], 2);
  EXPECT_DOUBLE_EQ(health["processes"][1]["age_seconds"].get<double>(), 1.0);
  EXPECT_EQ(health["uavs"][1]["fallback_steps"], 1);
  EXPECT_EQ(health["uavs"][1]["commands"], 2);
}

TEST(MissionView, LatePlansAreTheFallbackStepsWhosePlanTheViewerReceived) {
  MissionView view(twoUavs());
  // Robot 0: planned at steps 0, 1 and 2; fell back at 1 (its plan came too late) and at 2,
  // whose plan arrives after the command; step 3's fallback has no plan at all.
  view.setPlan(PlanView{RobotId(0), 0, {0.1}, {}});
  view.setPlan(PlanView{RobotId(0), 1, {0.1}, {}});
  view.noteCommand(RobotId(0), 0, false);
  view.noteCommand(RobotId(0), 1, true);
  view.noteCommand(RobotId(0), 2, true);
  view.noteCommand(RobotId(0), 3, true);
  EXPECT_EQ(view.latePlans(RobotId(0)), 1);
  view.setPlan(PlanView{RobotId(0), 2, {0.1}, {}});
  EXPECT_EQ(view.latePlans(RobotId(0)), 2) << "a plan that arrives after the command counts";
  view.noteCommand(RobotId(0), 1, true);  // a duplicate sample of the same command
  EXPECT_EQ(view.fallbackSteps(RobotId(0)), 3);
  EXPECT_EQ(view.commands(RobotId(0)), 4);
  EXPECT_EQ(view.plansReceived(RobotId(0)), 3);
  EXPECT_EQ(view.latePlans(RobotId(1)), 0);
  EXPECT_EQ(view.plansReceived(RobotId(1)), 0);

  const nlohmann::json uav = healthJson(view, 0.0)["uavs"][0];
  EXPECT_EQ(uav["robot"], 0);
  EXPECT_EQ(uav["late_plans"], 2);
  EXPECT_EQ(uav["fallback_steps"], 3);
  EXPECT_EQ(uav["plans"], 3);
  EXPECT_EQ(snapshotJson(view, 0.0)["uavs"][0]["late_plans"], 2);
}

TEST(MissionView, OffPlanStepsAreTheStepsWhoseNextPoseDidNotFlyThePlansFirstRoll) {
  MissionView view(twoUavs());
  const auto poseWithRoll = [](double roll) { return UavPose{0, 0, 100, 0, roll}; };
  view.setPlan(PlanView{RobotId(0), 0, {0.5, 0.0}, {}});
  view.setPlan(PlanView{RobotId(0), 1, {0.5}, {}});
  view.setPlan(PlanView{RobotId(0), 2, {-0.5}, {}});
  view.setPose(RobotId(0), 1, poseWithRoll(0.5));  // flew the plan of step 0
  view.setPose(RobotId(0), 2, poseWithRoll(0.0));  // not the plan of step 1
  EXPECT_EQ(view.offPlanSteps(RobotId(0)), 1) << "step 2's next pose is not known yet";
  view.setPose(RobotId(0), 3, poseWithRoll(0.5));  // not the plan of step 2
  EXPECT_EQ(view.offPlanSteps(RobotId(0)), 2);
  EXPECT_EQ(view.offPlanSteps(RobotId(1)), 0);
  EXPECT_EQ(healthJson(view, 0.0)["uavs"][0]["off_plan_steps"], 2);
  // The plan in force at a step is the newest made then or before.
  ASSERT_NE(view.planInForce(RobotId(0), 5), nullptr);
  EXPECT_EQ(view.planInForce(RobotId(0), 5)->step, 2);
  EXPECT_EQ(view.planInForce(RobotId(0), 1)->step, 1);
  EXPECT_EQ(view.planInForce(RobotId(1), 5), nullptr);
}

TEST(ViewJson, HealthCarriesTheViewersOwnDropsAndNullWithoutThem) {
  MissionView view(twoUavs());
  EXPECT_TRUE(healthJson(view, 0.0)["viewer_drops"].is_null()) << "a replay has no transport";
  runtime::DropCounters drops;
  drops.record(runtime::Topic::kUavPose, runtime::DropReason::kForeignMission);
  drops.record(runtime::Topic::kUavPose, runtime::DropReason::kForeignMission);
  drops.record(runtime::Topic::kHeartbeat, runtime::DropReason::kForeignMission);
  drops.record(runtime::Topic::kFusedEstimate, runtime::DropReason::kWrongSize);
  view.noteViewerDrops(drops);
  const std::uint64_t version = view.version();
  view.noteViewerDrops(drops);
  EXPECT_EQ(view.version(), version) << "the same counts are no change";

  const nlohmann::json json = healthJson(view, 0.0)["viewer_drops"];
  EXPECT_EQ(json["total"], 4);
  EXPECT_EQ(json["foreign_mission"], 3);
  EXPECT_EQ(json["invalid"], 1);
  EXPECT_EQ(json["duplicate"], 0);
  ASSERT_EQ(json["counts"].size(), 3u) << "only the non-zero counts";
  const nlohmann::json expected_first = {
      {"topic", "uav_pose"}, {"reason", "foreign_mission"}, {"count", 2}};
  EXPECT_EQ(json["counts"][0], expected_first);
  EXPECT_EQ(json["counts"][1]["reason"], "wrong_size");
  EXPECT_EQ(snapshotJson(view, 0.0)["health"]["viewer_drops"], json);

  drops.record(runtime::Topic::kPlan, runtime::DropReason::kNonFinite);
  view.noteViewerDrops(drops);
  EXPECT_NE(view.version(), version);
  EXPECT_EQ(healthJson(view, 0.0)["viewer_drops"]["invalid"], 2);
}

TEST(ViewJson, EllipseIsNullWhereTheCovarianceIsUnknown) {
  MissionView view(twoUavs());
  view.setEstimate(estimateAt(0, false));
  view.setEstimate(estimateAt(1, true));
  EXPECT_TRUE(targetEstimatesJson(view, 0)["targets"][0]["ellipse"].is_null());
  const nlohmann::json ellipse = targetEstimatesJson(view, 1)["targets"][0]["ellipse"];
  EXPECT_NEAR(ellipse["semi_major"].get<double>(), kConfidence95Scale2d * 2.0, 1e-12);
  EXPECT_NEAR(ellipse["semi_minor"].get<double>(), kConfidence95Scale2d * 1.0, 1e-12);
}

TEST(ViewJson, SnapshotHoldsPathsTheNewestEstimateAndTheObjectiveSeries) {
  MissionView view(twoUavs());
  for (int step = 0; step < 3; ++step) {
    view.setPose(RobotId(0), step, UavPose{double(step), 0, 100, 0, 0});
    view.setPose(RobotId(1), step, UavPose{0, double(step), 100, 0, 0});
    view.setEstimate(estimateAt(step, true));
  }
  const nlohmann::json snapshot = snapshotJson(view, 0.0);
  EXPECT_EQ(snapshot["type"], "snapshot");
  EXPECT_EQ(snapshot["step"], 2);
  EXPECT_EQ(snapshot["estimate_step"], 2);
  EXPECT_EQ(snapshot["mission"]["steps"], 3);
  ASSERT_EQ(snapshot["uavs"].size(), 2u);
  EXPECT_EQ(snapshot["uavs"][0]["path"].size(), 3u);
  EXPECT_EQ(snapshot["uavs"][0]["pose"]["x"], 2.0);
  EXPECT_EQ(snapshot["uavs"][1]["pose"]["y"], 2.0);
  ASSERT_EQ(snapshot["objective"].size(), 3u);
  EXPECT_EQ(snapshot["objective"][2]["value"], 0.5);
  EXPECT_EQ(snapshot["zones"][0]["radius"], 25.0);
}

}  // namespace
}  // namespace igmpc::viewer
