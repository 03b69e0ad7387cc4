// SPDX-License-Identifier: Apache-2.0
#include "services/viewer/live_viewer.h"

#include <thread>

#include "igmpc/logging.h"
#include "igmpc/runtime/inbox.h"
#include "igmpc/runtime/stop_signal.h"
#include "igmpc/viewer/live_view_feed.h"
#include "igmpc/viewer/viewer_announcement.h"
#include "igmpc/viewer/viewer_subscription.h"
#include "services/viewer/view_publisher.h"

namespace igmpc::viewer {

int runLiveViewer(const GeolocationMissionConfig& config, runtime::Transport& transport,
                  ViewerServer& server, const LiveViewerOptions& options) {
  const LiveViewFeed feed(config);
  MissionView view(missionLayout(config));
  ViewPublisher publisher(view, server);
  runtime::Inbox inbox;
  const ViewerSubscription subscription(transport, inbox);
  log()->info("viewer: watching {} ({} UAVs, {} steps) read-only{}", config.name,
              config.uavs.size(), config.steps,
              options.announce ? ", announced (its own heartbeat)" : "");
  std::optional<ViewerAnnouncement> announcement;
  if (options.announce)
    announcement.emplace(transport, config.name, options.heartbeat_period_seconds);
  int last_logged_step = -1;
  while (!runtime::stopRequested()) {
    if (std::optional<runtime::Sample> sample =
            inbox.pop(Clock::now() + std::chrono::milliseconds(100))) {
      feed.apply(*sample, unixSecondsNow(), view);
    }
    view.noteViewerDrops(transport.drops());
    if (announcement) announcement->update(view);
    publisher.publish();
    if (view.latestPoseStep() != last_logged_step) {
      last_logged_step = view.latestPoseStep();
      log()->debug("viewer: step {} of {}", last_logged_step, config.steps);
    }
    if (options.exit_when_finished && view.stepClock().finished &&
        view.estimate(config.steps) != nullptr) {
      publisher.publish(/*force_snapshot=*/true);
      log()->info("viewer: the mission finished; {} steps published", publisher.stepsPublished());
      // Let the server's thread send what was just posted.
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      break;
    }
  }
  return 0;
}

}  // namespace igmpc::viewer
