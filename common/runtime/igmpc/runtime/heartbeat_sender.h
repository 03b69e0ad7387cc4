// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

#include "igmpc/runtime/samples.h"
#include "igmpc/runtime/transport.h"

namespace igmpc::runtime {

/// Publishes a process's heartbeat every `period_seconds` from its own thread, so a long planning
/// step does not make the process look dead. Stops (after one last heartbeat) on destruction.
class HeartbeatSender {
 public:
  HeartbeatSender(Transport& transport, HeartbeatSample heartbeat, double period_seconds);
  HeartbeatSender(const HeartbeatSender&) = delete;
  HeartbeatSender& operator=(const HeartbeatSender&) = delete;
  ~HeartbeatSender();

  /// Updates what the next heartbeat says and sends it now.
  void update(int step, NodeState state);
  /// From now on the heartbeats say the process hears every peer it needs; sends one now.
  void markConnected();
  /// From now on the heartbeats say the process joined the mission at `step`; sends one now.
  void markJoined(int step);

 private:
  void sendLocked();

  Transport& transport_;
  double period_seconds_;
  std::mutex mutex_;
  std::condition_variable wake_;
  HeartbeatSample heartbeat_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace igmpc::runtime
