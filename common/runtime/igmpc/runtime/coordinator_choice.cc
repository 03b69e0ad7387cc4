// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/coordinator_choice.h"

#include <utility>

namespace igmpc::runtime {

Role roleOf(CoordinatorSlot slot) {
  return slot == CoordinatorSlot::kPrimary ? Role::kCoordinator : Role::kStandbyCoordinator;
}

std::optional<int> joinedAtStep(const PeerTable& peers, Role role) {
  const std::optional<HeartbeatSample> heartbeat = peers.lastHeartbeat(role);
  if (!heartbeat || heartbeat->joined_at_step < 0) return std::nullopt;
  return heartbeat->joined_at_step;
}

std::optional<CoordinatorSlot> followedCoordinator(const PeerTable& peers, Clock::time_point now,
                                                   double timeout_seconds) {
  std::optional<CoordinatorSlot> followed;
  int followed_joined_at = 0;
  for (CoordinatorSlot slot : {CoordinatorSlot::kPrimary, CoordinatorSlot::kStandby}) {
    const Role role = roleOf(slot);
    if (!peers.live(role, std::nullopt, now, timeout_seconds)) continue;
    const std::optional<int> joined_at = joinedAtStep(peers, role);
    if (!joined_at) continue;
    // Strictly earlier: on a tie the primary, looked at first, stays.
    if (!followed || *joined_at < followed_joined_at) {
      followed = slot;
      followed_joined_at = *joined_at;
    }
  }
  return followed;
}

}  // namespace igmpc::runtime
