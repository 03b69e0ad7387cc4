#include "igmpc/dds/peer_table.h"

#include <chrono>

namespace igmpc::dds {

void PeerTable::record(const HeartbeatSample& heartbeat, Clock::time_point now) {
  peers_[{static_cast<int>(heartbeat.role), heartbeat.robot.value}] = {now, heartbeat};
}

bool PeerTable::seen(Role role, RobotId robot) const {
  return peers_.contains({static_cast<int>(role), robot.value});
}

bool PeerTable::heardWithin(Role role, RobotId robot, Clock::time_point now,
                            double timeout_seconds) const {
  const auto peer = peers_.find({static_cast<int>(role), robot.value});
  if (peer == peers_.end()) return false;
  return std::chrono::duration<double>(now - peer->second.last_seen).count() <= timeout_seconds;
}

bool PeerTable::live(Role role, RobotId robot, Clock::time_point now,
                     double timeout_seconds) const {
  const auto peer = peers_.find({static_cast<int>(role), robot.value});
  if (peer == peers_.end()) return false;
  const NodeState state = peer->second.heartbeat.state;
  if (state == NodeState::kFinished || state == NodeState::kStopping) return false;
  return std::chrono::duration<double>(now - peer->second.last_seen).count() <= timeout_seconds;
}

std::optional<NodeState> PeerTable::state(Role role, RobotId robot) const {
  const auto peer = peers_.find({static_cast<int>(role), robot.value});
  if (peer == peers_.end()) return std::nullopt;
  return peer->second.heartbeat.state;
}

bool PeerTable::connected(Role role, RobotId robot) const {
  const auto peer = peers_.find({static_cast<int>(role), robot.value});
  return peer != peers_.end() && peer->second.heartbeat.connected;
}

std::optional<Clock::time_point> PeerTable::lastHeard(Role role, RobotId robot) const {
  const auto peer = peers_.find({static_cast<int>(role), robot.value});
  if (peer == peers_.end()) return std::nullopt;
  return peer->second.last_seen;
}

}  // namespace igmpc::dds
