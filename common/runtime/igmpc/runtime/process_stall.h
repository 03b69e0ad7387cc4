// SPDX-License-Identifier: Apache-2.0
#pragma once

// Stalls of this whole process (a SIGSTOP, a paused VM, a starved host), as seen from inside it.
// A process that was stopped for 20 s hears nothing for 20 s: judged by the time of their last
// heartbeat, every peer would look gone the moment it resumes, and the lockstep simulator would
// fly on without their commands (issue 23). PeerTable therefore counts a peer's silence only
// from the later of its last heartbeat and the end of this process's last stall.

#include "igmpc/core/clock.h"

namespace igmpc::runtime {

/// A gap this long between two wake-ups of the watch thread (which wakes every 100 ms) is a
/// stall of the process.
inline constexpr auto kStallThreshold = std::chrono::seconds(1);

/// When this process last resumed from a stall longer than kStallThreshold; Clock::time_point
/// {} (the epoch of the steady clock) if it never stalled. Starts the watch thread on first use;
/// it ends with the process.
Clock::time_point lastStallEnd();

/// Starts the watch thread now (idempotent), so that a stall soon after is seen.
void watchProcessStalls();

}  // namespace igmpc::runtime
