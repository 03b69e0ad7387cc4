// SPDX-License-Identifier: Apache-2.0
// The hot standby coordinator over the in-process transport: which coordinator the agents follow
// (followedCoordinator), and a primary that falls silent mid-mission in lockstep: the agents go
// on with the standby's plans without a fallback step, and the standby's record is the
// fault-free mission's, bit for bit. The same with real processes and signals: fault_test.cc.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <thread>

#include "agents/geolocation_agent_node.h"
#include "igmpc/logging.h"
#include "igmpc/runtime/coordinator_choice.h"
#include "igmpc/runtime/in_process_transport.h"
#include "igmpc/runtime/stop_signal.h"
#include "igmpc/scenario/run_record_io.h"
#include "igmpc/scenario/scenario.h"
#include "services/coordinator/geolocation_coordinator_node.h"
#include "simulator/geolocation_simulator_node.h"

namespace igmpc::runtime {
namespace {

HeartbeatSample coordinatorHeartbeat(Role role, int joined_at_step, std::uint64_t instance = 1) {
  HeartbeatSample heartbeat;
  heartbeat.role = role;
  heartbeat.state = NodeState::kRunning;
  heartbeat.joined_at_step = joined_at_step;
  heartbeat.instance = instance;
  return heartbeat;
}

TEST(CoordinatorChoice, AgentsFollowTheLiveCoordinatorThatJoinedFirst) {
  constexpr double kTimeout = 2.0;
  const Clock::time_point start = Clock::now();
  PeerTable peers(kTimeout);
  EXPECT_EQ(followedCoordinator(peers, start, kTimeout), std::nullopt);
  // Heard but still rebuilding (not joined): not followed.
  peers.record(coordinatorHeartbeat(Role::kCoordinator, -1), start);
  EXPECT_EQ(followedCoordinator(peers, start, kTimeout), std::nullopt);
  peers.record(coordinatorHeartbeat(Role::kStandbyCoordinator, 0), start);
  EXPECT_EQ(followedCoordinator(peers, start, kTimeout), CoordinatorSlot::kStandby);
  // Both from the start: the primary.
  peers.record(coordinatorHeartbeat(Role::kCoordinator, 0), start);
  EXPECT_EQ(followedCoordinator(peers, start, kTimeout), CoordinatorSlot::kPrimary);
  // The primary falls silent (dead or hung): the standby, which keeps heartbeating.
  const Clock::time_point later = start + std::chrono::seconds(3);
  peers.record(coordinatorHeartbeat(Role::kStandbyCoordinator, 0), later);
  EXPECT_EQ(followedCoordinator(peers, later, kTimeout), CoordinatorSlot::kStandby);
  // The old primary restarted (a new instance) and joined at step 12: it follows as the standby.
  peers.record(coordinatorHeartbeat(Role::kCoordinator, 12, 2), later);
  EXPECT_EQ(followedCoordinator(peers, later, kTimeout), CoordinatorSlot::kStandby);
  // The standby says it is stopping: the restarted primary.
  HeartbeatSample stopping = coordinatorHeartbeat(Role::kStandbyCoordinator, 0);
  stopping.state = NodeState::kStopping;
  peers.record(stopping, later);
  EXPECT_EQ(followedCoordinator(peers, later, kTimeout), CoordinatorSlot::kPrimary);
}

GeolocationMissionConfig standbyMission(int steps) {
  const Scenario scenario = loadScenario(IGMPC_SOURCE_DIR "/scenarios/geolocation_paper.textproto");
  GeolocationMissionConfig config = std::get<GeolocationMissionConfig>(scenario.mission);
  config.steps = steps;
  return config;
}

/// The primary coordinator's transport: after it published the fused estimate of `mute_after`,
/// nothing it publishes goes out any more (heartbeats included), as if it had died there; what
/// it receives still comes in.
class FallingSilentTransport final : public Transport {
 public:
  FallingSilentTransport(Transport& inner, int mute_after)
      : inner_(inner), mute_after_(mute_after) {}
  using Transport::subscribe;
  void advertise(Topic topic) override { inner_.advertise(topic); }
  void publish(const Sample& sample) override {
    if (silent_) return;
    inner_.publish(sample);
    if (const auto* fused = std::get_if<FusedEstimateSample>(&sample)) {
      silent_ = fused->step >= mute_after_;
    }
  }
  SubscriptionId subscribe(Topic topic, SampleHandler handler) override {
    return inner_.subscribe(topic, std::move(handler));
  }
  void unsubscribe(SubscriptionId subscription) override { inner_.unsubscribe(subscription); }
  bool flush(std::chrono::milliseconds timeout) override { return inner_.flush(timeout); }
  const DropCounters& drops() const override { return inner_.drops(); }
  bool silent() const { return silent_; }

 private:
  Transport& inner_;
  int mute_after_;
  std::atomic<bool> silent_ = false;
};

TEST(StandbyCoordinator, APrimaryFallenSilentIsReplacedWithoutAFallbackStepOrAChangedNumber) {
  if (const char* level = std::getenv("IGMPC_TEST_LOG_LEVEL")) setLogLevel(level);
  constexpr int kSteps = 16;
  constexpr int kMuteAfter = 6;
  constexpr double kLiveliness = 0.5;
  const GeolocationMissionConfig config = standbyMission(kSteps);
  const MissionRecord expected = runGeolocationMission(config);
  resetStop();
  InProcessTransport transport;
  FallingSilentTransport primary_transport(transport, kMuteAfter);

  SimulatorNodeOptions simulator_options;
  simulator_options.startup_timeout_seconds = 10.0;
  simulator_options.finish_timeout_seconds = 5.0;
  simulator_options.heartbeat_period_seconds = 0.05;
  simulator_options.liveliness_timeout_seconds = kLiveliness;
  simulator_options.expect_standby = true;
  GeolocationSimulatorNode simulator(config, transport, simulator_options);
  CoordinatorNodeOptions coordinator_options;
  coordinator_options.heartbeat_period_seconds = 0.05;
  coordinator_options.liveliness_timeout_seconds = kLiveliness;
  GeolocationCoordinatorNode primary(config, primary_transport, coordinator_options);
  coordinator_options.standby = true;
  GeolocationCoordinatorNode standby(config, transport, coordinator_options);
  std::vector<std::unique_ptr<GeolocationAgentNode>> agents;
  for (const GeolocationUavConfig& uav : config.uavs) {
    AgentNodeOptions options;
    options.robot = uav.id;
    options.heartbeat_period_seconds = 0.05;
    options.liveliness_timeout_seconds = kLiveliness;
    options.plan_timeout_seconds = 5.0;  // a plan not taken from the standby: a fallback step
    agents.push_back(std::make_unique<GeolocationAgentNode>(config, transport, options));
  }
  SimulatorReport simulator_report;
  CoordinatorReport standby_report;
  std::vector<AgentReport> agent_reports(agents.size());
  std::vector<std::thread> threads;
  threads.emplace_back([&] { simulator_report = simulator.run(); });
  threads.emplace_back([&] { primary.run(); });
  threads.emplace_back([&] { standby_report = standby.run(); });
  for (std::size_t i = 0; i < agents.size(); ++i) {
    threads.emplace_back([&, i] { agent_reports[i] = agents[i]->run(); });
  }
  for (std::thread& thread : threads) thread.join();

  ASSERT_TRUE(primary_transport.silent());
  EXPECT_TRUE(simulator_report.completed);
  EXPECT_EQ(simulator_report.missing_commands, 0);
  ASSERT_TRUE(standby_report.completed);
  for (const AgentReport& agent : agent_reports) {
    EXPECT_TRUE(agent.completed);
    EXPECT_EQ(agent.fallback_steps, 0) << "robot " << agent.robot.value;
    // From kMuteAfter on, the standby's plans. (Before, the primary's, but for a step whose
    // standby plan came while the primary's heartbeat had not yet said it joined: the standby
    // was then the one coordinator joined, and in lockstep its plan is the same.)
    for (const AgentStepRecord& step : agent.steps) {
      if (step.step >= kMuteAfter && step.step < kSteps) {
        EXPECT_TRUE(step.standby_plan) << "robot " << agent.robot.value << " step " << step.step;
      }
    }
    EXPECT_GE(agent.standby_plans, kSteps - kMuteAfter) << "robot " << agent.robot.value;
    EXPECT_EQ(agent.late_plans, 0);
  }
  ASSERT_TRUE(standby.record());
  EXPECT_EQ(runRecordToJson(*standby.record(), false), runRecordToJson(expected, false));
}

}  // namespace
}  // namespace igmpc::runtime
