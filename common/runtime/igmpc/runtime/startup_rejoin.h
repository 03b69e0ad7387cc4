// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string_view>

#include "igmpc/core/clock.h"
#include "igmpc/runtime/transport.h"

namespace igmpc::runtime {

/// Rejoins the domain (Transport::rejoin) when a process still does not hear every peer it needs
/// `after_seconds` into its start-up, and again each `after_seconds` after that, at most
/// `max_rejoins` times. Fast DDS 2.9.1 sometimes never completes the discovery or the secure
/// handshake of one pair of participants (docs/security.md); a new participant gets a fresh one
/// with every peer. Only before the mission starts: nothing published yet is lost.
class StartupRejoin {
 public:
  /// `after_seconds` <= 0: never rejoins.
  StartupRejoin(Transport& transport, double after_seconds, int max_rejoins = 3);

  /// Call while waiting for the start with whether every needed peer is heard; rejoins if that
  /// has been false for `after_seconds` since the start or the last rejoin. `who` names the
  /// process in the log. True if it rejoined now.
  bool check(bool hears_everyone, std::string_view who);

  int rejoins() const { return rejoins_; }

 private:
  Transport& transport_;
  double after_seconds_;
  int max_rejoins_;
  int rejoins_ = 0;
  Clock::time_point since_;
};

}  // namespace igmpc::runtime
