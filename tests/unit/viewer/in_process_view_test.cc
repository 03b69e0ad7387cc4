// SPDX-License-Identifier: Apache-2.0
// The view of a whole lockstep mission: the runtime nodes over the in-process transport, with a
// ViewerSubscription attached as igmpc-viewer attaches it to Fast DDS.
#include <gtest/gtest.h>

#include <memory>
#include <numeric>
#include <thread>

#include "agents/geolocation_agent_node.h"
#include "igmpc/runtime/in_process_transport.h"
#include "igmpc/runtime/stop_signal.h"
#include "igmpc/scenario/run_record_io.h"
#include "igmpc/viewer/foxglove_channels.h"
#include "igmpc/viewer/live_view_feed.h"
#include "igmpc/viewer/view_json.h"
#include "igmpc/viewer/viewer_subscription.h"
#include "paper_mission.h"
#include "services/coordinator/geolocation_coordinator_node.h"
#include "simulator/geolocation_simulator_node.h"

namespace igmpc::viewer {
namespace {

/// Runs the mission's nodes over `transport`; returns the coordinator's record.
MissionRecord runMission(const GeolocationMissionConfig& config, runtime::Transport& transport) {
  runtime::resetStop();
  runtime::SimulatorNodeOptions simulator_options;
  simulator_options.startup_timeout_seconds = 10.0;
  simulator_options.finish_timeout_seconds = 5.0;
  simulator_options.heartbeat_period_seconds = 0.05;
  runtime::GeolocationSimulatorNode simulator(config, transport, simulator_options);
  runtime::CoordinatorNodeOptions coordinator_options;
  coordinator_options.heartbeat_period_seconds = 0.05;
  runtime::GeolocationCoordinatorNode coordinator(config, transport, coordinator_options);
  std::vector<std::unique_ptr<runtime::GeolocationAgentNode>> agents;
  for (const GeolocationUavConfig& uav : config.uavs) {
    runtime::AgentNodeOptions options;
    options.robot = uav.id;
    options.heartbeat_period_seconds = 0.05;
    agents.push_back(std::make_unique<runtime::GeolocationAgentNode>(config, transport, options));
  }
  std::vector<std::thread> threads;
  threads.emplace_back([&] { simulator.run(); });
  threads.emplace_back([&] { coordinator.run(); });
  for (auto& agent : agents) threads.emplace_back([&] { agent->run(); });
  for (std::thread& thread : threads) thread.join();
  return coordinator.record().value_or(MissionRecord{});
}

TEST(InProcessView, EveryStepOfALockstepMissionIsSeenWithTheRecordsNumbers) {
  const GeolocationMissionConfig config = test::paperMissionOf(20);
  runtime::InProcessTransport transport;
  runtime::Inbox inbox;
  MissionRecord record;
  {
    const ViewerSubscription subscription(transport, inbox);
    record = runMission(config, transport);
  }
  ASSERT_EQ(record.steps, 20);

  const LiveViewFeed feed(config);
  MissionView view(missionLayout(config));
  std::vector<int> completed;
  std::vector<int> plan_steps;
  while (std::optional<runtime::Sample> sample = inbox.pop(Clock::now())) {
    feed.apply(*sample, 0.0, view);
    for (int step : view.takeCompletedSteps()) completed.push_back(step);
    for (int step : view.takeCompletedPlanSteps()) plan_steps.push_back(step);
  }
  std::vector<int> every_step(21);
  std::iota(every_step.begin(), every_step.end(), 0);
  EXPECT_EQ(completed, every_step);
  EXPECT_EQ(plan_steps.size(), 20u);

  for (int k = 0; k <= 20; ++k) {
    for (const RobotTrack& robot : record.robots) {
      const std::optional<UavPose> pose = view.pose(robot.id, k);
      ASSERT_TRUE(pose) << "step " << k;
      EXPECT_EQ(pose->x, robot.poses[k][0]) << "step " << k;
      EXPECT_EQ(pose->y, robot.poses[k][1]) << "step " << k;
    }
    // The objective the view computes from the fused estimate is the one the record holds.
    const EstimateAtStep* estimate = view.estimate(k);
    ASSERT_NE(estimate, nullptr);
    EXPECT_EQ(estimate->objective_name, record.objective_names[k]);
    EXPECT_NEAR(estimate->objective_value, record.objective_values[k],
                1e-12 * std::max(1.0, std::abs(record.objective_values[k])))
        << "step " << k;
    for (const TargetView& target : estimate->targets) {
      const TargetTrack& track = record.targets.at(static_cast<std::size_t>(target.id.value));
      EXPECT_EQ(target.estimate.x(), track.estimates[k].at(0)) << "step " << k;
    }
  }
  // The zones now are the paper's zones the record ends with.
  const EstimateAtStep* last = view.estimate(20);
  ASSERT_EQ(last->zones.size(), record.final_zones.size());
  for (std::size_t i = 0; i < last->zones.size(); ++i) {
    EXPECT_NEAR(last->zones[i].radius, record.final_zones[i].radius, 1e-9);
    EXPECT_NEAR(last->zones[i].centre.x(), record.final_zones[i].centre_x, 1e-9);
  }
  // Each plan starts at its UAV's pose of the step, and its first roll is what the UAV flew.
  for (const auto& [robot, plan] : view.plans()) {
    ASSERT_FALSE(plan.path.empty());
    EXPECT_EQ(plan.path.size(), 1 + plan.rolls.size() * LiveViewFeed::kPlanPointsPerStep);
    const UavPose start = *view.pose(robot, plan.step);
    EXPECT_EQ(plan.path.front().x(), start.x);
    const std::optional<UavPose> next = view.pose(robot, plan.step + 1);
    ASSERT_TRUE(next);
    EXPECT_NEAR(plan.path[LiveViewFeed::kPlanPointsPerStep].x(), next->x, 1e-6);
    EXPECT_NEAR(plan.path[LiveViewFeed::kPlanPointsPerStep].y(), next->y, 1e-6);
  }
  // Heartbeats of every process (simulator, coordinator, two agents).
  EXPECT_EQ(view.processes().size(), 2 + config.uavs.size());
  // Every step's Foxglove messages carry every UAV's pose.
  for (int k = 0; k <= 20; ++k) {
    const std::vector<FoxgloveMessage> messages = stepMessages(view, k);
    EXPECT_EQ(messages.at(0).payload["uavs"].size(), config.uavs.size());
  }
}

}  // namespace
}  // namespace igmpc::viewer
