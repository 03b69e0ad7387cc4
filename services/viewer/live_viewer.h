// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/runtime/transport.h"
#include "services/viewer/viewer_server.h"

namespace igmpc::viewer {

struct LiveViewerOptions {
  /// End once the simulator's clock says the mission finished and its last step is published
  /// (tests, launch-local.sh); otherwise serve until SIGINT or SIGTERM.
  bool exit_when_finished = false;
  /// Publish this viewer's heartbeat (role viewer), which says "connected" once the viewer hears
  /// every process of the mission and every writer of the topics it reads (notYetHeard): a
  /// simulator started with --wait-for-viewer holds step 0 until then, so the view has every
  /// step. Without it the viewer writes nothing at all.
  bool announce = false;
  /// Its heartbeat period [s] (the nodes' default).
  double heartbeat_period_seconds = 0.25;
};

/// Watches the mission `config` on `transport` read-only (ViewerSubscription; with `announce`
/// it writes its own heartbeat and nothing else) and serves its
/// view through `server` until a stop signal (or the end, with exit_when_finished). Returns the
/// exit code: 0.
int runLiveViewer(const GeolocationMissionConfig& config, runtime::Transport& transport,
                  ViewerServer& server, const LiveViewerOptions& options);

}  // namespace igmpc::viewer
