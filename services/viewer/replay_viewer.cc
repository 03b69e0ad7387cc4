// SPDX-License-Identifier: Apache-2.0
#include "services/viewer/replay_viewer.h"

#include <thread>

#include "igmpc/core/clock.h"
#include "igmpc/logging.h"
#include "igmpc/runtime/stop_signal.h"
#include "services/viewer/view_publisher.h"

namespace igmpc::viewer {
namespace {

/// Sleeps until `until` or a stop request, in slices short enough to notice the stop.
void sleepUntil(Clock::time_point until) {
  while (!runtime::stopRequested() && Clock::now() < until) {
    std::this_thread::sleep_until(std::min(until, Clock::now() + std::chrono::milliseconds(100)));
  }
}

}  // namespace

int runReplayViewer(const RunReplay& replay, ViewerServer& server,
                    const ReplayViewerOptions& options) {
  MissionView view(replay.layout());
  ViewPublisher publisher(view, server);
  const Clock::time_point wait_end = Clock::now() + durationOf(options.wait_for_client_seconds);
  while (server.listeners() == 0 && Clock::now() < wait_end && !runtime::stopRequested()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  // A Foxglove client subscribes one message per channel: its later subscriptions (the 3D scene,
  // say) arrive just after the first, which made it a listener. They get the first step too.
  if (server.listeners() > 0) sleepUntil(Clock::now() + std::chrono::milliseconds(250));
  log()->info("viewer: replaying {} ({} steps) at {}x", replay.layout().scenario,
              replay.layout().steps, options.speed);
  const Clock::duration period = durationOf(replay.layout().step_seconds / options.speed);
  const Clock::time_point start = Clock::now();
  for (std::size_t k = 0; k < replay.steps().size() && !runtime::stopRequested(); ++k) {
    sleepUntil(start + static_cast<long>(k) * period);
    replay.apply(k, view);
    publisher.publish(/*force_snapshot=*/true);
  }
  log()->info("viewer: replay done ({} steps published)", publisher.stepsPublished());
  if (options.exit_when_done) {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let the server send it
    return 0;
  }
  while (!runtime::stopRequested()) {
    publisher.publish();
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  return 0;
}

}  // namespace igmpc::viewer
