// SPDX-License-Identifier: Apache-2.0
// The skeleton of the runtime processes (node_lifecycle.h, step_ticker.h) over the in-process
// transport: the start-up handshake, the claim window, the waits and the end of a mission.
#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "igmpc/runtime/in_process_transport.h"
#include "igmpc/runtime/mission_identity.h"
#include "igmpc/runtime/node_lifecycle.h"
#include "igmpc/runtime/step_ticker.h"
#include "igmpc/runtime/stop_signal.h"

namespace igmpc::runtime {
namespace {

using std::chrono::milliseconds;

MissionIds twoRobots() { return {{RobotId(0), RobotId(1)}, {TargetId(0)}, 10}; }

HeartbeatSample heartbeatOf(Role role, std::optional<RobotId> robot,
                            NodeState state = NodeState::kRunning) {
  HeartbeatSample heartbeat{role, robot, 3, state, "s"};
  heartbeat.instance = processInstance() + 1;  // another process
  return heartbeat;
}

/// The heartbeats a node under test sent, as its peers receive them.
class HeartbeatLog {
 public:
  HeartbeatLog(Transport& transport, Role role)
      : transport_(transport),
        role_(role),
        subscription_(transport.subscribe(Topic::kHeartbeat, [this](const Sample& sample) {
          const auto& heartbeat = std::get<HeartbeatSample>(sample);
          if (heartbeat.role != role_ || heartbeat.instance != processInstance()) return;
          const std::lock_guard lock(mutex_);
          last_ = heartbeat;
        })) {}
  ~HeartbeatLog() { transport_.unsubscribe(subscription_); }

  std::optional<HeartbeatSample> last() const {
    const std::lock_guard lock(mutex_);
    return last_;
  }

 private:
  Transport& transport_;
  Role role_;
  SubscriptionId subscription_;
  mutable std::mutex mutex_;
  std::optional<HeartbeatSample> last_;
};

/// One node's endpoint, peer table and lifecycle over a shared in-process transport, started
/// (step clocks reach its handler). Its peers
/// fall silent only after 30 s: in these tests only their heartbeats' states end them.
struct TestNode {
  explicit TestNode(InProcessTransport& transport, PeerId identity, WaitRules waits = {})
      : endpoint(transport, twoRobots()),
        lifecycle(endpoint, peers,
                  {.identity = identity,
                   .name = "test node",
                   .scenario = "s",
                   .heartbeat_period_seconds = 0.05,
                   .liveliness_timeout_seconds = 30.0,
                   .simulator_timeout_seconds = 60.0,
                   .waits = std::move(waits)},
                  [this](const Sample& sample) { handled.push_back(topicOf(sample)); }) {
    lifecycle.start({Topic::kStepClock}, {});
  }

  /// A handshake of this node that never rejoins (the in-process transport has no discovery).
  StartupHandshake handshake(StartupRules rules) {
    rules.rejoin_after_seconds = 0.0;
    return StartupHandshake(lifecycle, peers, std::move(rules));
  }

  NodeEndpoint endpoint;
  PeerTable peers{30.0};
  std::vector<Topic> handled;  // what reached the node's own handler
  NodeLifecycle lifecycle;
};

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

TEST(NodeLifecycle, HeartbeatsGoToThePeerTableAndEverythingElseToTheNode) {
  InProcessTransport transport;
  TestNode node(transport, {Role::kCoordinator});
  transport.publish(heartbeatOf(Role::kSimulator, std::nullopt));
  transport.publish(StepClockSample{0, 10, false, false});
  node.lifecycle.drain();
  EXPECT_TRUE(node.peers.seen(Role::kSimulator));
  EXPECT_FALSE(node.peers.seen(Role::kSimulator, RobotId(0)));
  ASSERT_EQ(node.handled.size(), 1u);
  EXPECT_EQ(node.handled.front(), Topic::kStepClock);
}

TEST(StartupHandshake, WaitsUntilEveryNeededPeerIsHeard) {
  InProcessTransport transport;
  TestNode node(transport, {Role::kCoordinator});
  StartupHandshake handshake =
      node.handshake({.needed = {{Role::kSimulator}, {Role::kAgent, RobotId(0)}}});
  const auto heardAll = [&] { return handshake.everyoneHeard(); };
  transport.publish(heartbeatOf(Role::kSimulator, std::nullopt));
  // Agent 1 is not the agent it needs.
  transport.publish(heartbeatOf(Role::kAgent, RobotId(1)));
  EXPECT_FALSE(handshake.await(heardAll, Clock::now() + milliseconds(300)));
  EXPECT_FALSE(handshake.everyoneHeard());
  EXPECT_TRUE(handshake.ready({Role::kSimulator}));
  std::thread agent([&] {
    std::this_thread::sleep_for(milliseconds(200));
    transport.publish(heartbeatOf(Role::kAgent, RobotId(0)));
  });
  const Clock::time_point start = Clock::now();
  EXPECT_TRUE(handshake.await(heardAll, Clock::now() + std::chrono::seconds(10)));
  EXPECT_GE(secondsSince(start), 0.15);
  agent.join();
}

TEST(StartupHandshake, ReadyNeedsConnectedPeersWhenTheRulesSaySo) {
  InProcessTransport transport;
  TestNode node(transport, {Role::kSimulator});
  StartupHandshake handshake =
      node.handshake({.needed = {{Role::kCoordinator}}, .needs_connected = true});
  HeartbeatSample coordinator = heartbeatOf(Role::kCoordinator, std::nullopt);
  transport.publish(coordinator);
  EXPECT_FALSE(handshake.awaitEveryone(Clock::duration::zero(), milliseconds(300)));
  EXPECT_TRUE(handshake.everyoneHeard());
  EXPECT_FALSE(handshake.everyoneReady());
  coordinator.connected = true;
  transport.publish(coordinator);
  EXPECT_TRUE(handshake.awaitEveryone(Clock::duration::zero(), std::chrono::seconds(10)));
}

TEST(StartupHandshake, ReturnsFalseOnAStopRequest) {
  InProcessTransport transport;
  TestNode node(transport, {Role::kCoordinator});
  StartupHandshake handshake = node.handshake({.needed = {{Role::kSimulator}}});
  std::thread stopper([] {
    std::this_thread::sleep_for(milliseconds(200));
    requestStop();
  });
  const Clock::time_point start = Clock::now();
  EXPECT_FALSE(handshake.await([&] { return handshake.everyoneHeard(); }));
  EXPECT_LT(secondsSince(start), 5.0);
  stopper.join();
  resetStop();
}

TEST(StartupHandshake, SaysConnectedOnlyAfterTheClaimWindow) {
  InProcessTransport transport;
  HeartbeatLog sent(transport, Role::kAgent);
  TestNode node(transport, {Role::kAgent, RobotId(0)});
  StartupHandshake handshake = node.handshake(
      {.needed = {{Role::kSimulator}, {Role::kCoordinator}}, .claim_window = milliseconds(500)});
  transport.publish(heartbeatOf(Role::kSimulator, std::nullopt));
  transport.publish(heartbeatOf(Role::kCoordinator, std::nullopt));
  EXPECT_FALSE(handshake.await([] { return false; }, Clock::now() + milliseconds(100)));
  ASSERT_TRUE(sent.last().has_value());
  EXPECT_FALSE(sent.last()->connected);  // heard everyone, but the window has not passed
  EXPECT_FALSE(handshake.claim(Clock::now() + std::chrono::seconds(10)).has_value());
  ASSERT_TRUE(sent.last().has_value());
  EXPECT_TRUE(sent.last()->connected);
}

TEST(StartupHandshake, TheClaimWindowRefusesALiveRivalOfItsOwnRobot) {
  InProcessTransport transport;
  TestNode node(transport, {Role::kAgent, RobotId(1)});
  StartupHandshake handshake =
      node.handshake({.needed = {{Role::kSimulator}}, .claim_window = std::chrono::seconds(5)});
  transport.publish(heartbeatOf(Role::kSimulator, std::nullopt));
  // Neither a finished instance of its robot, nor a live agent of another robot, is a rival.
  transport.publish(heartbeatOf(Role::kAgent, RobotId(1), NodeState::kFinished));
  transport.publish(heartbeatOf(Role::kAgent, RobotId(0)));
  HeartbeatSample rival = heartbeatOf(Role::kAgent, RobotId(1));
  rival.instance += 1;
  rival.step = 7;
  std::thread second([&] {
    std::this_thread::sleep_for(milliseconds(200));
    transport.publish(rival);
  });
  const Clock::time_point start = Clock::now();
  const std::optional<HeartbeatSample> claimed =
      handshake.claim(Clock::now() + std::chrono::seconds(10));
  second.join();
  ASSERT_TRUE(claimed.has_value());
  EXPECT_EQ(claimed->step, 7);
  EXPECT_EQ(claimed->instance, rival.instance);
  EXPECT_LT(secondsSince(start), 4.0);  // refused at once, not at the end of the window
}

TEST(StartupHandshake, TheClaimWindowPassesWithoutARival) {
  InProcessTransport transport;
  TestNode node(transport, {Role::kAgent, RobotId(1)});  // its own heartbeats are no rival
  StartupHandshake handshake =
      node.handshake({.needed = {{Role::kSimulator}}, .claim_window = milliseconds(300)});
  transport.publish(heartbeatOf(Role::kSimulator, std::nullopt));
  const Clock::time_point start = Clock::now();
  EXPECT_FALSE(handshake.claim(Clock::now() + std::chrono::seconds(10)).has_value());
  EXPECT_GE(secondsSince(start), 0.25);
  EXPECT_LT(secondsSince(start), 5.0);
}

TEST(NodeLifecycle, AGoneSimulatorEndsTheWaitsOfANodeWhoseRulesSaySo) {
  InProcessTransport transport;
  TestNode ends(transport, {Role::kAgent, RobotId(0)});
  TestNode waits(transport, {Role::kAgent, RobotId(1)}, {.end_when_simulator_gone = false});
  transport.publish(heartbeatOf(Role::kSimulator, std::nullopt, NodeState::kStopping));
  const auto never = [] { return false; };
  Clock::time_point start = Clock::now();
  EXPECT_FALSE(ends.lifecycle.waitFor(never, Clock::now() + std::chrono::seconds(10)));
  EXPECT_LT(secondsSince(start), 5.0);
  EXPECT_TRUE(ends.lifecycle.simulatorGone());
  EXPECT_FALSE(ends.lifecycle.awaitStepData(never));
  start = Clock::now();
  EXPECT_FALSE(waits.lifecycle.waitFor(never, Clock::now() + milliseconds(300)));
  EXPECT_GE(secondsSince(start), 0.25);
}

TEST(NodeLifecycle, AwaitStepDataRunsItsRoundsUntilTheDataArrives) {
  InProcessTransport transport;
  TestNode node(transport, {Role::kAgent, RobotId(0)});
  transport.publish(heartbeatOf(Role::kSimulator, std::nullopt));
  int rounds = 0;
  std::thread clock([&] {
    std::this_thread::sleep_for(milliseconds(1500));
    transport.publish(StepClockSample{1, 10, false, false});
  });
  EXPECT_TRUE(
      node.lifecycle.awaitStepData([&] { return !node.handled.empty(); }, [&] { ++rounds; }));
  clock.join();
  EXPECT_EQ(rounds, 2);  // a round lasts a second at most
}

TEST(NodeLifecycle, TheEndSaysFinishedOnlyWhenCompleted) {
  for (const bool completed : {true, false}) {
    InProcessTransport transport;
    HeartbeatLog sent(transport, Role::kSimulator);
    TestNode node(transport, {Role::kSimulator});
    node.lifecycle.step(4);
    NodeReport report;
    report.steps_done = 4;
    node.lifecycle.end(report, completed, {});
    EXPECT_EQ(report.completed, completed);
    EXPECT_FALSE(report.stopped);
    ASSERT_TRUE(sent.last().has_value());
    EXPECT_EQ(sent.last()->state, completed ? NodeState::kFinished : NodeState::kStopping);
    EXPECT_EQ(sent.last()->step, 4);
    EXPECT_FALSE(sent.last()->robot.has_value());
  }
}

TEST(NodeLifecycle, TheEndOfACompletedMissionLingersUntilItsPeersAreDone) {
  InProcessTransport transport;
  TestNode node(transport, {Role::kSimulator});
  transport.publish(heartbeatOf(Role::kAgent, RobotId(0)));
  node.lifecycle.drain();
  std::thread agent([&] {
    std::this_thread::sleep_for(milliseconds(300));
    transport.publish(heartbeatOf(Role::kAgent, RobotId(0), NodeState::kFinished));
  });
  const NodeEnding ending{.linger_for = {{Role::kAgent, RobotId(0)}}, .linger_seconds = 10.0};
  Clock::time_point start = Clock::now();
  NodeReport report;
  node.lifecycle.end(report, true, ending);
  agent.join();
  EXPECT_GE(secondsSince(start), 0.25);
  EXPECT_LT(secondsSince(start), 8.0);
  // An incomplete mission does not linger: its live peers are not waited for.
  TestNode stopped(transport, {Role::kSimulator});
  transport.publish(heartbeatOf(Role::kAgent, RobotId(1)));
  start = Clock::now();
  stopped.lifecycle.end(report, false,
                        {.linger_for = {{Role::kAgent, RobotId(1)}}, .linger_seconds = 10.0});
  EXPECT_LT(secondsSince(start), 5.0);
}

TEST(StepTicker, RealTimeTicksEveryStepFromItsFirstAndLockstepAfterTheCommandTimeout) {
  const Clock::time_point before = Clock::now();
  StepTicker real_time(StepMode::kRealTime, 2.0, 5, 100.0);
  const Clock::time_point after = Clock::now();
  EXPECT_FALSE(real_time.lockstep());
  EXPECT_GE(real_time.tick(5), before + std::chrono::seconds(2));
  EXPECT_LE(real_time.tick(5), after + std::chrono::seconds(2));
  EXPECT_GE(real_time.tick(7), before + std::chrono::seconds(6));
  StepTicker lockstep(StepMode::kLockstep, 2.0, 0, 100.0);
  EXPECT_TRUE(lockstep.lockstep());
  EXPECT_GE(lockstep.tick(9), Clock::now() + std::chrono::seconds(99));
  std::this_thread::sleep_for(milliseconds(50));
  EXPECT_GE(lockstep.stepDone(), 0.04);
  EXPECT_LT(lockstep.stepDone(), 0.04);  // counted from the step before
}

}  // namespace
}  // namespace igmpc::runtime
