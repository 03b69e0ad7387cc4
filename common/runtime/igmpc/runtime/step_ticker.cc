// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/step_ticker.h"

#include <chrono>

namespace igmpc::runtime {

StepTicker::StepTicker(StepMode mode, double step_seconds, int first_step,
                       double command_timeout_seconds)
    : mode_(mode),
      step_seconds_(step_seconds),
      first_step_(first_step),
      command_timeout_seconds_(command_timeout_seconds),
      start_(Clock::now()),
      step_start_(start_) {}

Clock::time_point StepTicker::tick(int k) const {
  return lockstep() ? Clock::now() + durationOf(command_timeout_seconds_)
                    : start_ + durationOf((k + 1 - first_step_) * step_seconds_);
}

double StepTicker::stepDone() {
  const Clock::time_point now = Clock::now();
  const double seconds = std::chrono::duration<double>(now - step_start_).count();
  step_start_ = now;
  return seconds;
}

}  // namespace igmpc::runtime
