// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "igmpc/viewer/run_replay.h"
#include "services/viewer/viewer_server.h"

namespace igmpc::viewer {

struct ReplayViewerOptions {
  /// Steps per step length: 1 is the mission's own pace, 10 ten times faster [> 0].
  double speed = 1.0;
  /// Wait this long for a first listener (a page, or a Foxglove client with a subscription)
  /// before the first step [s] (0: start at once).
  double wait_for_client_seconds = 0.0;
  /// End after the last step instead of serving until SIGINT or SIGTERM.
  bool exit_when_done = false;
};

/// Plays `replay` through `server`, one step every step_seconds / speed. Returns 0.
int runReplayViewer(const RunReplay& replay, ViewerServer& server,
                    const ReplayViewerOptions& options);

}  // namespace igmpc::viewer
