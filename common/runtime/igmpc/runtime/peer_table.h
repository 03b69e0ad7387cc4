// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <tuple>

#include "igmpc/core/clock.h"
#include "igmpc/runtime/samples.h"

namespace igmpc::runtime {

/// What PeerTable::record made of a heartbeat.
enum class HeartbeatClaim {
  kAccepted,  ///< Recorded: its process is the one this table knows for its role and robot.
  /// Ignored: another live process (another instance) holds the role and robot, for example a
  /// second agent started for one robot. kNewRival the first time that instance is heard.
  kNewRival,
  kRival,
};

/// A process of a mission as its heartbeats name it: its role and, for an agent, its robot.
struct PeerId {
  Role role = Role::kAgent;
  std::optional<RobotId> robot{};  ///< None for the simulator and the coordinator.

  /// By role, then robot (none first): PeerTable's order.
  friend bool operator<(const PeerId& a, const PeerId& b) {
    return std::tie(a.role, a.robot) < std::tie(b.role, b.robot);
  }
};

/// Empty if a process may use these timings, else the first bad one and why: the liveliness
/// timeout is positive and the heartbeat period shorter than it (a peer must be heard at least
/// once per timeout). The runtime nodes' options validate with it.
std::string checkLivenessTimings(double heartbeat_period_seconds,
                                 double liveliness_timeout_seconds);

/// The other processes of a mission as their heartbeats describe them: who was seen, when last,
/// and in which state. Used from the runtime's own thread.
class PeerTable {
 public:
  /// `liveliness_timeout_seconds`: a process not heard of for this long no longer holds its
  /// role and robot, so a restarted one (a new instance) takes its place.
  /// Silence is counted from the later of a peer's last heartbeat and the end of this
  /// process's last stall (process_stall.h).
  explicit PeerTable(double liveliness_timeout_seconds = 10.0);

  /// Records `heartbeat` unless a live process of another instance holds its role and robot
  /// (heard within the liveliness timeout, neither finished nor stopping).
  HeartbeatClaim record(const HeartbeatSample& heartbeat, Clock::time_point now);
  /// Instances ignored so far because another live process held their role and robot.
  int rivals() const { return static_cast<int>(rivals_.size()); }

  /// Heard from at all. A peer is named by its role and, for an agent, its robot (none for the
  /// simulator and the coordinator), as in PeerId.
  bool seen(Role role, std::optional<RobotId> robot = std::nullopt) const;
  /// Heard from within `timeout_seconds` before `now`, whatever its state.
  bool heardWithin(Role role, std::optional<RobotId> robot, Clock::time_point now,
                   double timeout_seconds) const;
  /// Heard from within `timeout_seconds` before `now`, and not finished or stopping.
  bool live(Role role, std::optional<RobotId> robot, Clock::time_point now,
            double timeout_seconds) const;
  std::optional<NodeState> state(Role role, std::optional<RobotId> robot = std::nullopt) const;
  /// Its last heartbeat said it hears every peer it needs (HeartbeatSample::connected).
  bool connected(Role role, std::optional<RobotId> robot = std::nullopt) const;
  std::optional<Clock::time_point> lastHeard(Role role,
                                             std::optional<RobotId> robot = std::nullopt) const;
  /// Its last heartbeat, if it was heard.
  std::optional<HeartbeatSample> lastHeartbeat(Role role,
                                               std::optional<RobotId> robot = std::nullopt) const;
  /// The furthest step any peer not of role `except` says, in its last heartbeat, that it is
  /// running; 0 if none is running. > 0 when a process starts into a mission under way.
  int furthestRunningStep(Role except) const;
  /// The simulator is gone for a process that joined at `joined`: never heard and
  /// `timeout_seconds` have passed since, or it said it is stopping, or it has been silent that
  /// long. A finished simulator still heartbeats until its peers are done, so it is not gone.
  bool simulatorGone(Clock::time_point joined, double timeout_seconds) const;

 private:
  struct Peer {
    Clock::time_point last_seen;
    HeartbeatSample heartbeat;
  };
  // Seconds `peer` has been silent at `now`, not counting time this process was stalled.
  static double silentFor(const Peer& peer, Clock::time_point now);
  double liveliness_timeout_seconds_;
  std::map<PeerId, Peer> peers_;
  std::set<std::uint64_t> rivals_;
};

/// Logs, as an error, a heartbeat `record` refused as a new rival (once per instance): two live
/// processes claim one role and robot. `receiver` names the process that heard it.
void reportRival(HeartbeatClaim claim, const HeartbeatSample& heartbeat, std::string_view receiver);

}  // namespace igmpc::runtime
