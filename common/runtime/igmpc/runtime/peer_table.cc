// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/peer_table.h"

#include <algorithm>
#include <chrono>

#include "igmpc/logging.h"
#include "igmpc/runtime/process_stall.h"

namespace igmpc::runtime {

PeerTable::PeerTable(double liveliness_timeout_seconds)
    : liveliness_timeout_seconds_(liveliness_timeout_seconds) {
  watchProcessStalls();
}

double PeerTable::silentFor(const Peer& peer, Clock::time_point now) {
  // While this process was stalled it heard nobody: that is not the peer's silence.
  const Clock::time_point since = std::max(peer.last_seen, lastStallEnd());
  return std::chrono::duration<double>(now - since).count();
}

HeartbeatClaim PeerTable::record(const HeartbeatSample& heartbeat, Clock::time_point now) {
  const auto [peer, first] =
      peers_.try_emplace({heartbeat.role, heartbeat.robot}, Peer{now, heartbeat});
  if (first) return HeartbeatClaim::kAccepted;
  // Viewers (igmpc-viewer --announce) watch; two of them are no rivals: the last one heard counts.
  if (heartbeat.role != Role::kViewer && peer->second.heartbeat.instance != heartbeat.instance &&
      live(heartbeat.role, heartbeat.robot, now, liveliness_timeout_seconds_)) {
    return rivals_.insert(heartbeat.instance).second ? HeartbeatClaim::kNewRival
                                                     : HeartbeatClaim::kRival;
  }
  peer->second = {now, heartbeat};
  return HeartbeatClaim::kAccepted;
}

bool PeerTable::seen(Role role, std::optional<RobotId> robot) const {
  return peers_.contains(PeerId{role, robot});
}

bool PeerTable::heardWithin(Role role, std::optional<RobotId> robot, Clock::time_point now,
                            double timeout_seconds) const {
  const auto peer = peers_.find(PeerId{role, robot});
  if (peer == peers_.end()) return false;
  return silentFor(peer->second, now) <= timeout_seconds;
}

bool PeerTable::live(Role role, std::optional<RobotId> robot, Clock::time_point now,
                     double timeout_seconds) const {
  const auto peer = peers_.find(PeerId{role, robot});
  if (peer == peers_.end()) return false;
  const NodeState state = peer->second.heartbeat.state;
  if (state == NodeState::kFinished || state == NodeState::kStopping) return false;
  return silentFor(peer->second, now) <= timeout_seconds;
}

std::optional<NodeState> PeerTable::state(Role role, std::optional<RobotId> robot) const {
  const auto peer = peers_.find(PeerId{role, robot});
  if (peer == peers_.end()) return std::nullopt;
  return peer->second.heartbeat.state;
}

bool PeerTable::connected(Role role, std::optional<RobotId> robot) const {
  const auto peer = peers_.find(PeerId{role, robot});
  return peer != peers_.end() && peer->second.heartbeat.connected;
}

std::optional<Clock::time_point> PeerTable::lastHeard(Role role,
                                                      std::optional<RobotId> robot) const {
  const auto peer = peers_.find(PeerId{role, robot});
  if (peer == peers_.end()) return std::nullopt;
  return peer->second.last_seen;
}

std::optional<HeartbeatSample> PeerTable::lastHeartbeat(Role role,
                                                        std::optional<RobotId> robot) const {
  const auto peer = peers_.find(PeerId{role, robot});
  if (peer == peers_.end()) return std::nullopt;
  return peer->second.heartbeat;
}

int PeerTable::furthestRunningStep(Role except) const {
  int furthest = 0;
  for (const auto& [key, peer] : peers_) {
    const HeartbeatSample& heartbeat = peer.heartbeat;
    if (heartbeat.role == except || heartbeat.state != NodeState::kRunning) continue;
    furthest = std::max(furthest, heartbeat.step);
  }
  return furthest;
}

bool PeerTable::simulatorGone(Clock::time_point joined, double timeout_seconds) const {
  const Clock::time_point now = Clock::now();
  if (!seen(Role::kSimulator)) return now - joined > durationOf(timeout_seconds);
  return state(Role::kSimulator) == NodeState::kStopping ||
         !heardWithin(Role::kSimulator, std::nullopt, now, timeout_seconds);
}

void reportRival(HeartbeatClaim claim, const HeartbeatSample& heartbeat,
                 std::string_view receiver) {
  if (claim != HeartbeatClaim::kNewRival) return;
  log()->error(
      "{}: a second live {}{} (instance {:016x}) while another process holds it: its heartbeats "
      "are ignored. Two processes for one {} corrupt a mission: stop the one started last",
      receiver, roleName(heartbeat.role),
      heartbeat.robot ? " for robot " + std::to_string(heartbeat.robot->value) : "",
      heartbeat.instance, heartbeat.robot ? "robot" : "role");
}

std::string checkLivenessTimings(double heartbeat_period_seconds,
                                 double liveliness_timeout_seconds) {
  if (!(liveliness_timeout_seconds > 0.0)) return "liveliness_timeout_seconds: must be > 0";
  if (!(heartbeat_period_seconds > 0.0 && heartbeat_period_seconds < liveliness_timeout_seconds)) {
    return "heartbeat_period_seconds: must be in (0, liveliness_timeout_seconds)";
  }
  return {};
}

}  // namespace igmpc::runtime
