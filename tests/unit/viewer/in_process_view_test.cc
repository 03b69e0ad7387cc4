// SPDX-License-Identifier: Apache-2.0
// The view of a whole lockstep mission: the runtime nodes over the in-process transport, with a
// ViewerSubscription attached as igmpc-viewer attaches it to Fast DDS.
#include <gtest/gtest.h>

#include <atomic>
#include <map>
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
#include "igmpc/viewer/viewer_announcement.h"
#include "igmpc/viewer/viewer_subscription.h"
#include "paper_mission.h"
#include "services/coordinator/geolocation_coordinator_node.h"
#include "simulator/geolocation_simulator_node.h"

namespace igmpc::viewer {
namespace {

/// What the mission's processes said of a run: the coordinator's record and every report.
struct MissionRun {
  MissionRecord record;
  runtime::CoordinatorReport coordinator;
  std::vector<runtime::AgentReport> agents;  ///< In scenario order.
};

/// Runs the mission's nodes over `transport`.
MissionRun runMission(const GeolocationMissionConfig& config, runtime::Transport& transport,
                      bool wait_for_viewer = false) {
  runtime::resetStop();
  runtime::SimulatorNodeOptions simulator_options;
  simulator_options.wait_for_viewer = wait_for_viewer;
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
  MissionRun run;
  run.agents.resize(agents.size());
  std::vector<std::thread> threads;
  threads.emplace_back([&] { simulator.run(); });
  threads.emplace_back([&] { run.coordinator = coordinator.run(); });
  for (std::size_t i = 0; i < agents.size(); ++i) {
    threads.emplace_back([&, i] { run.agents[i] = agents[i]->run(); });
  }
  for (std::thread& thread : threads) thread.join();
  run.record = coordinator.record().value_or(MissionRecord{});
  return run;
}

TEST(InProcessView, EveryStepOfALockstepMissionIsSeenWithTheRecordsNumbers) {
  const GeolocationMissionConfig config = test::paperMissionOf(20);
  runtime::InProcessTransport transport;
  runtime::Inbox inbox;
  MissionRun run;
  {
    const ViewerSubscription subscription(transport, inbox);
    run = runMission(config, transport);
  }
  const MissionRecord& record = run.record;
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
  // The counts of the health channel are the processes' own: the in-process transport loses
  // nothing, so a plan late at an agent is one the viewer has.
  view.noteViewerDrops(transport.drops());
  const nlohmann::json health = healthJson(view, 0.0);
  ASSERT_EQ(health["uavs"].size(), run.agents.size());
  for (std::size_t i = 0; i < run.agents.size(); ++i) {
    const runtime::AgentReport& agent = run.agents[i];
    const nlohmann::json& uav = health["uavs"][i];
    EXPECT_EQ(uav["robot"], agent.robot.value);
    EXPECT_EQ(uav["commands"], agent.steps_done) << "one command a step";
    EXPECT_EQ(uav["fallback_steps"], agent.fallback_steps);
    EXPECT_EQ(uav["late_plans"], agent.late_plans);
    EXPECT_EQ(uav["plans"], record.steps) << "a plan at every step 0..T-1";
    // The coordinator counts a step off plan if any UAV was.
    EXPECT_LE(uav["off_plan_steps"], run.coordinator.off_plan_steps);
  }
  EXPECT_EQ(health["viewer_drops"]["total"], 0) << health["viewer_drops"];
  // Every step's Foxglove messages carry every UAV's pose, and its scene an entity per UAV and
  // per target.
  for (int k = 0; k <= 20; ++k) {
    const std::vector<FoxgloveMessage> messages = stepMessages(view, k, 0);
    EXPECT_EQ(messages.at(0).payload["uavs"].size(), config.uavs.size());
    ASSERT_EQ(messages.back().channel, FoxgloveChannel::kScene);
    EXPECT_EQ(messages.back().payload["entities"].size(),
              config.uavs.size() + config.targets.size())
        << "step " << k;
  }
}

/// What an announced viewer saw of a mission it joined before the start.
struct AnnouncedView {
  bool connected = false;
  int poses_before_connected = 0;
  std::vector<int> completed_steps;
};

/// The mission with an announced viewer on its own thread, as igmpc-viewer --announce runs it,
/// which says it is connected only `hold` after it first hears everything (notYetHeard empty).
AnnouncedView watchAnnounced(const GeolocationMissionConfig& config, bool wait_for_viewer,
                             std::chrono::milliseconds hold) {
  runtime::InProcessTransport transport;
  runtime::Inbox inbox;
  const ViewerSubscription subscription(transport, inbox);
  std::atomic<bool> mission_over = false;
  AnnouncedView seen;
  std::thread viewer([&] {
    ViewerAnnouncement announcement(transport, config.name, 0.05);
    const LiveViewFeed feed(config);
    MissionView view(missionLayout(config));
    std::optional<Clock::time_point> heard_everything_at;
    while (!mission_over) {
      if (std::optional<runtime::Sample> sample =
              inbox.pop(Clock::now() + std::chrono::milliseconds(20))) {
        if (std::holds_alternative<runtime::UavPoseSample>(*sample) && !seen.connected) {
          ++seen.poses_before_connected;
        }
        feed.apply(*sample, 0.0, view);
      }
      for (int step : view.takeCompletedSteps()) seen.completed_steps.push_back(step);
      if (!heard_everything_at && notYetHeard(view, transport).empty()) {
        heard_everything_at = Clock::now();
      }
      if (heard_everything_at && Clock::now() - *heard_everything_at >= hold) {
        seen.connected = announcement.update(view);
      }
    }
    while (std::optional<runtime::Sample> sample = inbox.pop(Clock::now())) {
      feed.apply(*sample, 0.0, view);
    }
    for (int step : view.takeCompletedSteps()) seen.completed_steps.push_back(step);
  });
  runMission(config, transport, wait_for_viewer);
  mission_over = true;
  viewer.join();
  return seen;
}

TEST(InProcessView, ASimulatorWaitingForTheViewerStartsOnceTheViewerHearsTheMission) {
  const GeolocationMissionConfig config = test::paperMissionOf(5);
  const AnnouncedView waited =
      watchAnnounced(config, /*wait_for_viewer=*/true, std::chrono::milliseconds(500));
  EXPECT_TRUE(waited.connected);
  EXPECT_EQ(waited.poses_before_connected, 0) << "step 0 started before the viewer heard it all";
  EXPECT_EQ(waited.completed_steps, (std::vector<int>{0, 1, 2, 3, 4, 5}));

  // The control: without --wait-for-viewer the same viewer misses the start of the mission.
  const AnnouncedView not_waited =
      watchAnnounced(config, /*wait_for_viewer=*/false, std::chrono::milliseconds(500));
  EXPECT_GT(not_waited.poses_before_connected, 0);
}

/// A transport whose readers have matched `matched` writers of each topic it names.
class MatchedWritersTransport : public runtime::Transport {
 public:
  explicit MatchedWritersTransport(std::map<runtime::Topic, int> matched)
      : matched_(std::move(matched)) {}
  using Transport::subscribe;
  void advertise(runtime::Topic) override {}
  void publish(const runtime::Sample&) override {}
  runtime::SubscriptionId subscribe(runtime::Topic, runtime::SampleHandler) override { return 0; }
  void unsubscribe(runtime::SubscriptionId) override {}
  bool flush(std::chrono::milliseconds) override { return true; }
  const runtime::DropCounters& drops() const override { return drops_; }
  std::optional<int> matchedWriters(runtime::Topic topic) const override {
    auto found = matched_.find(topic);
    return found == matched_.end() ? std::optional<int>() : found->second;
  }

 private:
  std::map<runtime::Topic, int> matched_;
  runtime::DropCounters drops_;
};

TEST(ViewerAnnouncement, NotYetHeardNamesTheSilentProcessesAndTheUnmatchedWriters) {
  const GeolocationMissionConfig config = test::paperMissionOf(5);
  MissionView view(missionLayout(config));
  const auto heartbeat = [&](runtime::Role role, std::optional<RobotId> robot) {
    runtime::HeartbeatSample sample;
    sample.role = role;
    sample.robot = robot;
    view.noteHeartbeat(sample, 0.0);
  };
  const runtime::InProcessTransport no_discovery;
  EXPECT_EQ(notYetHeard(view, no_discovery), "simulator, coordinator, agent-0, agent-1");
  heartbeat(runtime::Role::kSimulator, std::nullopt);
  heartbeat(runtime::Role::kAgent, RobotId{1});
  EXPECT_EQ(notYetHeard(view, no_discovery), "coordinator, agent-0");
  heartbeat(runtime::Role::kCoordinator, std::nullopt);
  heartbeat(runtime::Role::kAgent, RobotId{0});
  EXPECT_EQ(notYetHeard(view, no_discovery), "");

  // Every reader must also have matched every writer of its topic: one per agent for commands.
  const MatchedWritersTransport one_agent({{runtime::Topic::kStepClock, 1},
                                           {runtime::Topic::kUavPose, 1},
                                           {runtime::Topic::kFusedEstimate, 1},
                                           {runtime::Topic::kPlan, 0},
                                           {runtime::Topic::kCommand, 1}});
  const std::string missing = notYetHeard(view, one_agent);
  EXPECT_NE(missing.find("(0 of 1 writers)"), std::string::npos) << missing;
  EXPECT_NE(missing.find("(1 of 2 writers)"), std::string::npos) << missing;
  const MatchedWritersTransport all({{runtime::Topic::kStepClock, 1},
                                     {runtime::Topic::kUavPose, 1},
                                     {runtime::Topic::kFusedEstimate, 1},
                                     {runtime::Topic::kPlan, 1},
                                     {runtime::Topic::kCommand, 2}});
  EXPECT_EQ(notYetHeard(view, all), "");
}

}  // namespace
}  // namespace igmpc::viewer
