// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/startup_rejoin.h"

#include <chrono>

#include "igmpc/logging.h"

namespace igmpc::runtime {

StartupRejoin::StartupRejoin(Transport& transport, double after_seconds, int max_rejoins)
    : transport_(transport),
      after_seconds_(after_seconds),
      max_rejoins_(max_rejoins),
      since_(Clock::now()) {}

bool StartupRejoin::check(bool hears_everyone, std::string_view who) {
  const Clock::time_point now = Clock::now();
  if (hears_everyone || after_seconds_ <= 0.0 || rejoins_ >= max_rejoins_ ||
      now - since_ < std::chrono::duration<double>(after_seconds_)) {
    return false;
  }
  ++rejoins_;
  log()->warn(
      "{}: a peer it needs is still not heard {:.0f} s into the start-up; rejoining the "
      "domain as a new participant ({} of at most {})",
      who, after_seconds_, rejoins_, max_rejoins_);
  transport_.rejoin();
  since_ = Clock::now();
  return true;
}

}  // namespace igmpc::runtime
