// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/heartbeat_sender.h"

#include <chrono>
#include <exception>

#include "igmpc/logging.h"
#include "igmpc/runtime/mission_identity.h"

namespace igmpc::runtime {

HeartbeatSender::HeartbeatSender(Transport& transport, HeartbeatSample heartbeat,
                                 double period_seconds)
    : transport_(transport), period_seconds_(period_seconds), heartbeat_(std::move(heartbeat)) {
  heartbeat_.instance = processInstance();
  transport_.advertise(Topic::kHeartbeat);
  thread_ = std::thread([this] {
    std::unique_lock lock(mutex_);
    while (!stopping_) {
      sendLocked();
      wake_.wait_for(lock, std::chrono::duration<double>(period_seconds_),
                     [this] { return stopping_; });
    }
  });
}

HeartbeatSender::~HeartbeatSender() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void HeartbeatSender::update(int step, NodeState state) {
  const std::lock_guard lock(mutex_);
  if (heartbeat_.step == step && heartbeat_.state == state) return;
  heartbeat_.step = step;
  heartbeat_.state = state;
  sendLocked();
}

void HeartbeatSender::markConnected() {
  const std::lock_guard lock(mutex_);
  if (heartbeat_.connected) return;
  heartbeat_.connected = true;
  sendLocked();
}

void HeartbeatSender::markJoined(int step) {
  const std::lock_guard lock(mutex_);
  if (heartbeat_.joined_at_step == step) return;
  heartbeat_.joined_at_step = step;
  sendLocked();
}

void HeartbeatSender::sendLocked() {
  try {
    transport_.publish(heartbeat_);
  } catch (const std::exception& error) {
    log()->warn("heartbeat not sent: {}", error.what());
  }
}

}  // namespace igmpc::runtime
