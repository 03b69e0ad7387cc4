// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <vector>

#include "igmpc/runtime/inbox.h"
#include "igmpc/runtime/transport.h"

namespace igmpc::viewer {

/// The viewer's only contact with the Transport: it subscribes to the topics a view reads and
/// pushes every sample into an inbox, so the mission's threads only ever append to a queue.
/// Read-only: it never advertises or publishes anything, so no process of the mission waits for
/// the viewer or counts it as a peer (only a ViewerAnnouncement, asked for with --announce,
/// writes a heartbeat). Unsubscribes on destruction.
class ViewerSubscription {
 public:
  /// The topics a view reads: step clock, UAV poses, fused estimates, plans, commands,
  /// heartbeats.
  static constexpr std::array<runtime::Topic, 6> kTopics = {
      runtime::Topic::kStepClock, runtime::Topic::kUavPose, runtime::Topic::kFusedEstimate,
      runtime::Topic::kPlan,      runtime::Topic::kCommand, runtime::Topic::kHeartbeat};

  /// Subscribes `inbox` (which must outlive this object) to kTopics on `transport`.
  ViewerSubscription(runtime::Transport& transport, runtime::Inbox& inbox);
  ~ViewerSubscription();
  ViewerSubscription(const ViewerSubscription&) = delete;
  ViewerSubscription& operator=(const ViewerSubscription&) = delete;

 private:
  runtime::Transport& transport_;
  std::vector<runtime::SubscriptionId> subscriptions_;
};

}  // namespace igmpc::viewer
