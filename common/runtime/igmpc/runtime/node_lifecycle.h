// SPDX-License-Identifier: Apache-2.0
#pragma once

// The skeleton every runtime process runs on (as rclcpp_lifecycle's LifecycleNode owns
// configure, activate and shutdown and a node writes only its callbacks): topic wiring, the
// heartbeat, the wait loops with their stop and liveness checks, the start-up handshake with
// its rejoins and claim window, and the end of a mission. A node keeps only its mission logic.

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "igmpc/core/clock.h"
#include "igmpc/runtime/heartbeat_sender.h"
#include "igmpc/runtime/node_endpoint.h"
#include "igmpc/runtime/node_report.h"
#include "igmpc/runtime/peer_table.h"
#include "igmpc/runtime/resource_usage.h"
#include "igmpc/runtime/samples.h"
#include "igmpc/runtime/startup_rejoin.h"
#include "igmpc/runtime/transport.h"

namespace igmpc::runtime {

/// How NodeLifecycle::waitFor waits, fixed for the life of a node.
struct WaitRules {
  /// A gone simulator (PeerTable::simulatorGone) ends a wait, as a stop request does.
  bool end_when_simulator_gone = true;
  /// Handles every queued sample before looking at the wait's condition (first, and after each
  /// sample): liveness judged on heartbeats not yet handled would make a live peer look silent.
  bool drain = false;
  /// Called after each poll (the coordinator notes there the agents it lost or got back).
  std::function<void()> after_poll{};
};

/// Who a process is and how it waits (NodeLifecycle).
struct NodeLifecycleOptions {
  PeerId identity{};       ///< What its heartbeats say it is.
  std::string name{};      ///< Names it in the log: "agent 0", "coordinator", "simulator".
  std::string scenario{};  ///< The scenario's name, which its heartbeats carry.
  NodeState first_state = NodeState::kRunning;  ///< What its heartbeats say until step().
  double heartbeat_period_seconds = 0.25;
  double liveliness_timeout_seconds = 10.0;  ///< A peer silent this long is not live [s].
  /// The simulator is gone once silent (or, never heard, this process started) this long [s].
  double simulator_timeout_seconds = 60.0;
  WaitRules waits{};
};

/// How a mission ends (NodeLifecycle::end).
struct NodeEnding {
  /// After a completed mission, flush this long at most, so the peers receive the last samples
  /// before this writer goes (NodeReport::finish); 500 ms otherwise.
  std::chrono::milliseconds completed_flush{2000};
  /// After a completed mission and before the flush, go on handling samples until none of these
  /// peers is live, `linger_seconds` at most: the simulator keeps its transient-local samples
  /// available until its peers are done with them.
  std::vector<PeerId> linger_for{};
  double linger_seconds = 0.0;
};

/// The skeleton of one runtime process over its endpoint and peer table (both the node's). The
/// node gives its sample handler; heartbeats never reach it: they go to the peer table (a rival
/// is logged, reportRival, and the first rival of this process's own identity kept, rival()).
/// start() wires the topics and starts the heartbeat, waitFor() and awaitStepData() wait with
/// the stop and liveness checks, step() says the step in the heartbeat, end() ends the mission.
/// Used from the node's own thread.
class NodeLifecycle {
 public:
  /// `handle` is given every valid sample but the heartbeats, on the node's thread (in waitFor,
  /// awaitStepData and drain). Nothing is wired or sent before start().
  NodeLifecycle(NodeEndpoint& endpoint, PeerTable& peers, NodeLifecycleOptions options,
                SampleHandler handle);
  NodeLifecycle(const NodeLifecycle&) = delete;
  NodeLifecycle& operator=(const NodeLifecycle&) = delete;

  /// Subscribes to `subscribe` and to the heartbeats, advertises `advertise`, starts the
  /// heartbeat (first_state, step 0) and the time simulatorGone() counts from.
  void start(const std::vector<TopicSubscription>& subscribe, const std::vector<Topic>& advertise);

  /// Handles every sample already received, without waiting.
  void drain();
  /// Handles samples until `done()` (true), or until `until`, a stop request or, with
  /// WaitRules::end_when_simulator_gone, a gone simulator (false).
  bool waitFor(const std::function<bool()>& done, Clock::time_point until);
  /// Waits for the data of a step in rounds of a second: each round runs `before_round` (the
  /// agent catches up there when it is behind), then waits for `arrived()`. True when a round
  /// ended with it, false at a stop request or once the simulator is gone.
  bool awaitStepData(const std::function<bool()>& arrived,
                     const std::function<void()>& before_round = {});

  /// The simulator is gone (PeerTable::simulatorGone) for this process, started at start().
  bool simulatorGone() const;
  /// `peer` is live now (heard within the liveliness timeout, neither finished nor stopping).
  bool live(const PeerId& peer) const;
  /// The first heartbeat of another live process (another instance) claiming this process's
  /// own role and robot, for example a second agent started for one robot.
  const std::optional<HeartbeatSample>& rival() const { return rival_; }

  /// The heartbeat says the process runs `step` (HeartbeatSender::update). After start(), as
  /// markConnected() and end().
  void step(int step);
  /// From now on the heartbeats say the process hears every peer it needs.
  void markConnected();
  /// From now on the heartbeats say the process joined the mission at `step` (a coordinator's,
  /// for the agents' CoordinatorChoice).
  void markJoined(int step);

  /// The end, the last call: sets report.completed to `completed`, report.stopped to
  /// stopRequested() and report.mission_cpu_seconds (from the first step() on), the heartbeat says
  /// kFinished (completed) or kStopping, lingers as `ending` says, then NodeReport::finish (flush,
  /// counts, drops, rivals) and the heartbeat stops.
  void end(NodeReport& report, bool completed, const NodeEnding& ending);

  /// What names the process in the log (NodeLifecycleOptions::name).
  const std::string& name() const { return options_.name; }
  /// The endpoint's transport (for StartupRejoin).
  Transport& transport() { return endpoint_.transport(); }

 private:
  // The node's handler, heartbeats aside.
  void handle(const Sample& sample);

  NodeEndpoint& endpoint_;
  PeerTable& peers_;
  NodeLifecycleOptions options_;
  SampleHandler handle_;
  Clock::time_point started_;
  std::optional<HeartbeatSample> rival_;
  std::optional<HeartbeatSender> heartbeat_;
  std::optional<ResourceUsage> at_first_step_;  // for NodeReport::mission_cpu_seconds
};

/// What a process waits for before its mission starts (StartupHandshake).
struct StartupRules {
  std::vector<PeerId> needed{};  ///< The peers it must hear.
  /// Each needed peer must also say it hears every peer it needs (HeartbeatSample::connected).
  bool needs_connected = false;
  /// This process says it is connected once it has heard every needed peer for this long: a
  /// rival of its own role and robot would be heard within it (heartbeats come each period).
  /// None: it never says so (nobody waits for it: the simulator).
  std::optional<Clock::duration> claim_window{};
  /// Rejoin the domain when a needed peer is still not heard after this long [s], and again each
  /// time as long after (StartupRejoin); <= 0: never.
  double rejoin_after_seconds = 15.0;
};

/// The start-up handshake of one process: waits until the peers it needs are heard, says it is
/// connected when it heard them all (after its claim window), and rejoins the domain while one
/// is still missing. Used from the node's own thread, before its mission starts.
class StartupHandshake {
 public:
  StartupHandshake(NodeLifecycle& node, const PeerTable& peers, StartupRules rules);

  /// `peer` was heard and, if the rules need it, says it is connected.
  bool ready(const PeerId& peer) const;
  /// Every needed peer is ready().
  bool everyoneReady() const;
  /// Every needed peer was heard.
  bool everyoneHeard() const;

  /// Waits in rounds of a second until `started()` (true), or a stop request, `deadline` or
  /// `give_up()` (false). Between rounds it rejoins the domain while a needed peer is not heard;
  /// throughout, it marks this process connected as the rules say.
  bool await(const std::function<bool()>& started,
             Clock::time_point deadline = Clock::time_point::max(),
             const std::function<bool()>& give_up = {});
  /// The simulator's wait: until every needed peer is ready() and `start_delay` has passed, or
  /// `timeout` (never before the delay) or a stop request. True if every needed peer was ready.
  bool awaitEveryone(Clock::duration start_delay, Clock::duration timeout);
  /// Waits until the claim window has passed since every needed peer was heard, or a rival of
  /// this process's own identity was heard, `until` at most; the rival, if one was heard.
  const std::optional<HeartbeatSample>& claim(Clock::time_point until);

  /// Rejoins done so far.
  int rejoins() const { return rejoin_.rejoins(); }

 private:
  // Notes when every needed peer was first heard; marks connected once the claim window passed.
  void update();
  bool claimed() const;

  NodeLifecycle& node_;
  const PeerTable& peers_;
  StartupRules rules_;
  StartupRejoin rejoin_;
  std::optional<Clock::time_point> heard_everyone_at_;
};

}  // namespace igmpc::runtime
