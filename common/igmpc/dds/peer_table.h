#pragma once

#include <map>
#include <optional>
#include <utility>

#include "igmpc/dds/samples.h"
#include "igmpc/planning/plan.h"

namespace igmpc::dds {

/// The other processes of a mission as their heartbeats describe them: who was seen, when last,
/// and in which state. Used from the runtime's own thread.
class PeerTable {
 public:
  void record(const HeartbeatSample& heartbeat, Clock::time_point now);

  bool seen(Role role, RobotId robot = RobotId(-1)) const;
  /// Heard from within `timeout_seconds` before `now`, whatever its state.
  bool heardWithin(Role role, RobotId robot, Clock::time_point now, double timeout_seconds) const;
  /// Heard from within `timeout_seconds` before `now`, and not finished or stopping.
  bool live(Role role, RobotId robot, Clock::time_point now, double timeout_seconds) const;
  std::optional<NodeState> state(Role role, RobotId robot = RobotId(-1)) const;
  /// Its last heartbeat said it hears every peer it needs (HeartbeatSample::connected).
  bool connected(Role role, RobotId robot = RobotId(-1)) const;
  std::optional<Clock::time_point> lastHeard(Role role, RobotId robot = RobotId(-1)) const;

 private:
  struct Peer {
    Clock::time_point last_seen;
    HeartbeatSample heartbeat;
  };
  std::map<std::pair<int, int>, Peer> peers_;
};

}  // namespace igmpc::dds
