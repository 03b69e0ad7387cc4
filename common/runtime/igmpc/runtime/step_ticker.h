// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "igmpc/core/clock.h"
#include "igmpc/runtime/step_mode.h"

namespace igmpc::runtime {

/// A simulator's step clock: when the step k -> k + 1 is due, and the wall time of each step.
class StepTicker {
 public:
  /// Steps from `first_step` on, counted from now. Lockstep: a step is due
  /// `command_timeout_seconds` after its wait began (the step deadline: it advances without the
  /// commands still missing then); real time: every `step_seconds` from now.
  StepTicker(StepMode mode, double step_seconds, int first_step, double command_timeout_seconds);

  /// Lockstep: a step may advance as soon as every live agent's command arrived.
  bool lockstep() const { return mode_ == StepMode::kLockstep; }
  /// When the step `k` -> `k` + 1 is due; ask when its wait begins.
  Clock::time_point tick(int k) const;
  /// A step was published: the wall time since the one before [s].
  double stepDone();

 private:
  StepMode mode_;
  double step_seconds_;
  int first_step_;
  double command_timeout_seconds_;
  Clock::time_point start_;
  Clock::time_point step_start_;
};

}  // namespace igmpc::runtime
