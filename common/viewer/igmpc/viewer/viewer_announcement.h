// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>
#include <string>

#include "igmpc/core/clock.h"
#include "igmpc/runtime/heartbeat_sender.h"
#include "igmpc/runtime/transport.h"
#include "igmpc/viewer/mission_view.h"

namespace igmpc::viewer {

/// What a viewer does not hear yet of the mission `view` shows, before it starts: the processes
/// whose heartbeat it has not heard (the simulator, the coordinator, every UAV's agent), then the
/// topics it reads whose writers its readers have not all matched (the simulator's step clock
/// and poses, the coordinator's fused estimates and plans, every agent's commands). Empty once
/// it hears everything: from then on it receives every step, so a simulator started with
/// --wait-for-viewer may start step 0 (igmpc-viewer --announce says so in its heartbeat).
///
/// Matched writers are counted per domain, not per mission: a second mission on the domain can
/// only make this say "heard" early for its topics, never late.
std::string notYetHeard(const MissionView& view, const runtime::Transport& transport);

/// igmpc-viewer --announce: the viewer's heartbeat (role viewer, its only sample), which says
/// "connected" from the first update() at which notYetHeard() is empty; until then update() logs
/// what is missing, every 5 s.
class ViewerAnnouncement {
 public:
  ViewerAnnouncement(runtime::Transport& transport, const std::string& scenario,
                     double heartbeat_period_seconds);

  /// Says "connected" once the viewer hears everything of `view`'s mission. True from then on.
  bool update(const MissionView& view);

 private:
  runtime::Transport& transport_;
  runtime::HeartbeatSender heartbeat_;
  bool connected_ = false;
  Clock::time_point last_log_;
};

}  // namespace igmpc::viewer
