// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <chrono>
#include <cstdint>

#include "igmpc/core/clock.h"
#include "igmpc/viewer/mission_view.h"
#include "services/viewer/viewer_server.h"

namespace igmpc::viewer {

/// Sends what changed in a view to the server, live and in replay alike: each completed step's
/// Foxglove messages (poses, estimates, zones, objective, 3D scene) and each step's plans,
/// never coalesced, with the newest step's scene again when plans arrive; the page's snapshot at
/// most every `snapshot_period`; the health channel once a second.
class ViewPublisher {
 public:
  ViewPublisher(MissionView& view, ViewerServer& server,
                std::chrono::milliseconds snapshot_period = std::chrono::milliseconds(100));

  /// Publishes what changed since the last call. `force_snapshot`: send the snapshot now even
  /// within the period (a replay's every step, the end of a mission).
  void publish(bool force_snapshot = false);
  /// Steps whose messages were published.
  std::int64_t stepsPublished() const { return steps_published_; }

 private:
  MissionView& view_;
  ViewerServer& server_;
  std::chrono::milliseconds snapshot_period_;
  std::uint64_t snapshot_version_ = ~std::uint64_t{0};
  Clock::time_point last_snapshot_{};
  Clock::time_point last_health_{};
  std::int64_t steps_published_ = 0;
  int newest_step_published_ = -1;
};

/// Seconds since the Unix epoch (the clock heartbeat ages are measured on).
double unixSecondsNow();

}  // namespace igmpc::viewer
