// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <algorithm>
#include <chrono>

namespace igmpc {

/// The monotonic clock of planning deadlines and of the runtime's timeouts.
using Clock = std::chrono::steady_clock;

/// `seconds` as a Clock duration, capped at 1e9 s: an option may say "no limit" with a huge
/// number, and the conversion must not overflow.
inline Clock::duration durationOf(double seconds) {
  return std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(std::min(seconds, 1e9)));
}

}  // namespace igmpc
