// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>

#include "igmpc/core/clock.h"
#include "igmpc/runtime/peer_table.h"

namespace igmpc::runtime {

/// The two coordinators a mission may have: the primary and a hot standby
/// (igmpc-coordinator --standby). Both fuse every contribution and plan every step; in lockstep
/// their plans are the same numbers.
enum class CoordinatorSlot { kPrimary, kStandby };

/// The role a coordinator in `slot` heartbeats as.
Role roleOf(CoordinatorSlot slot);

/// The step the coordinator of `role` says in its last heartbeat it joined the mission at; none
/// if it was not heard or has not joined yet (still rebuilding).
std::optional<int> joinedAtStep(const PeerTable& peers, Role role);

/// The coordinator whose plans an agent follows at `now` (docs/reliability.md, "A standby
/// coordinator"): of the coordinators that are live (heard within `timeout_seconds`, not
/// finished or stopping) and have joined the mission (HeartbeatSample::joined_at_step >= 0),
/// the one that joined first, the primary on a tie. So the standby takes over when the primary
/// dies or hangs, and a restarted primary, which joins later, follows as the standby. None when
/// no coordinator is live and joined.
std::optional<CoordinatorSlot> followedCoordinator(const PeerTable& peers, Clock::time_point now,
                                                   double timeout_seconds);

}  // namespace igmpc::runtime
