// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/node_lifecycle.h"

#include <algorithm>
#include <utility>

#include "igmpc/runtime/mission_identity.h"
#include "igmpc/runtime/stop_signal.h"

namespace igmpc::runtime {

NodeLifecycle::NodeLifecycle(NodeEndpoint& endpoint, PeerTable& peers, NodeLifecycleOptions options,
                             SampleHandler handle)
    : endpoint_(endpoint),
      peers_(peers),
      options_(std::move(options)),
      handle_(std::move(handle)),
      started_(Clock::now()) {}

void NodeLifecycle::start(const std::vector<TopicSubscription>& subscribe,
                          const std::vector<Topic>& advertise) {
  started_ = Clock::now();
  for (const TopicSubscription& subscription : subscribe) {
    endpoint_.subscribe(subscription.topic, subscription.filter);
  }
  endpoint_.subscribe(Topic::kHeartbeat);
  for (Topic topic : advertise) endpoint_.advertise(topic);
  heartbeat_.emplace(endpoint_.transport(),
                     HeartbeatSample{options_.identity.role, options_.identity.robot, 0,
                                     options_.first_state, options_.scenario},
                     options_.heartbeat_period_seconds);
}

void NodeLifecycle::handle(const Sample& sample) {
  const auto* heartbeat = std::get_if<HeartbeatSample>(&sample);
  if (heartbeat == nullptr) {
    handle_(sample);
    return;
  }
  reportRival(peers_.record(*heartbeat, Clock::now()), *heartbeat, options_.name);
  // Another live process claiming this one's role and robot: the first heard is kept.
  if (!rival_ && heartbeat->role == options_.identity.role &&
      heartbeat->robot == options_.identity.robot && heartbeat->instance != processInstance() &&
      heartbeat->state != NodeState::kFinished && heartbeat->state != NodeState::kStopping) {
    rival_ = *heartbeat;
  }
}

void NodeLifecycle::drain() {
  while (auto sample = endpoint_.next(Clock::now())) handle(*sample);
}

bool NodeLifecycle::waitFor(const std::function<bool()>& done, Clock::time_point until) {
  const WaitRules& rules = options_.waits;
  if (rules.drain) drain();
  while (!done()) {
    if (stopRequested() || Clock::now() >= until ||
        (rules.end_when_simulator_gone && simulatorGone())) {
      return false;
    }
    if (auto sample = endpoint_.next(std::min(until, Clock::now() + kPollPeriod))) {
      handle(*sample);
      if (rules.drain) drain();
    }
    if (rules.after_poll) rules.after_poll();
  }
  return true;
}

bool NodeLifecycle::awaitStepData(const std::function<bool()>& arrived,
                                  const std::function<void()>& before_round) {
  while (!stopRequested() && !simulatorGone()) {
    if (before_round) before_round();
    if (waitFor(arrived, Clock::now() + std::chrono::seconds(1))) return true;
  }
  return false;
}

bool NodeLifecycle::simulatorGone() const {
  return peers_.simulatorGone(started_, options_.simulator_timeout_seconds);
}

bool NodeLifecycle::live(const PeerId& peer) const {
  return peers_.live(peer.role, peer.robot, Clock::now(), options_.liveliness_timeout_seconds);
}

void NodeLifecycle::step(int step) {
  if (!at_first_step_) at_first_step_ = resourceUsage();
  heartbeat_->update(step, NodeState::kRunning);
}

void NodeLifecycle::markConnected() { heartbeat_->markConnected(); }

void NodeLifecycle::markJoined(int step) { heartbeat_->markJoined(step); }

void NodeLifecycle::end(NodeReport& report, bool completed, const NodeEnding& ending) {
  report.completed = completed;
  report.stopped = stopRequested();
  if (at_first_step_) {
    const ResourceUsage now = resourceUsage();
    report.mission_cpu_seconds = now.user_cpu_seconds + now.system_cpu_seconds -
                                 at_first_step_->user_cpu_seconds -
                                 at_first_step_->system_cpu_seconds;
  }
  heartbeat_->update(report.steps_done, completed ? NodeState::kFinished : NodeState::kStopping);
  if (completed && !ending.linger_for.empty()) {
    const auto peersDone = [&] {
      return std::none_of(ending.linger_for.begin(), ending.linger_for.end(),
                          [&](const PeerId& peer) { return live(peer); });
    };
    waitFor(peersDone, Clock::now() + durationOf(ending.linger_seconds));
  }
  report.finish(endpoint_, peers_, ending.completed_flush);
  heartbeat_.reset();
}

StartupHandshake::StartupHandshake(NodeLifecycle& node, const PeerTable& peers, StartupRules rules)
    : node_(node),
      peers_(peers),
      rules_(std::move(rules)),
      rejoin_(node.transport(), rules_.rejoin_after_seconds) {}

bool StartupHandshake::ready(const PeerId& peer) const {
  return peers_.seen(peer.role, peer.robot) &&
         (!rules_.needs_connected || peers_.connected(peer.role, peer.robot));
}

bool StartupHandshake::everyoneReady() const {
  return std::all_of(rules_.needed.begin(), rules_.needed.end(),
                     [&](const PeerId& peer) { return ready(peer); });
}

bool StartupHandshake::everyoneHeard() const {
  return std::all_of(rules_.needed.begin(), rules_.needed.end(),
                     [&](const PeerId& peer) { return peers_.seen(peer.role, peer.robot); });
}

void StartupHandshake::update() {
  if (!rules_.claim_window || !everyoneHeard()) return;
  if (!heard_everyone_at_) heard_everyone_at_ = Clock::now();
  if (claimed()) node_.markConnected();
}

bool StartupHandshake::claimed() const {
  return rules_.claim_window && heard_everyone_at_ &&
         Clock::now() - *heard_everyone_at_ >= *rules_.claim_window;
}

bool StartupHandshake::await(const std::function<bool()>& started, Clock::time_point deadline,
                             const std::function<bool()>& give_up) {
  const auto startedNow = [&] {
    update();
    return started();
  };
  while (true) {
    if (node_.waitFor(startedNow, std::min(deadline, Clock::now() + std::chrono::seconds(1)))) {
      return true;
    }
    if (stopRequested() || Clock::now() >= deadline || (give_up && give_up())) return false;
    rejoin_.check(everyoneHeard(), node_.name());
  }
}

bool StartupHandshake::awaitEveryone(Clock::duration start_delay, Clock::duration timeout) {
  const Clock::time_point now = Clock::now();
  const Clock::time_point earliest_start = now + start_delay;
  return await([&] { return everyoneReady() && Clock::now() >= earliest_start; },
               std::max(now + timeout, earliest_start));
}

const std::optional<HeartbeatSample>& StartupHandshake::claim(Clock::time_point until) {
  node_.waitFor(
      [&] {
        update();
        return node_.rival().has_value() || claimed();
      },
      until);
  return node_.rival();
}

}  // namespace igmpc::runtime
