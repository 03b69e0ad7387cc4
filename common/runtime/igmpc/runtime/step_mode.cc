// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime/step_mode.h"

#include <algorithm>

#include "igmpc/core/error.h"

namespace igmpc::runtime {

std::string_view stepModeName(StepMode mode) {
  return mode == StepMode::kLockstep ? "lockstep" : "realtime";
}

StepMode parseStepMode(const std::string& text) {
  if (text == "lockstep") return StepMode::kLockstep;
  if (text == "realtime") return StepMode::kRealTime;
  throw InvalidArgument("step mode: expected lockstep or realtime, got '" + text + "'");
}

double planningBudgetSeconds(StepMode mode, double deadline_seconds, double real_time_fraction,
                             double step_seconds) {
  if (mode != StepMode::kRealTime) return deadline_seconds;
  return std::min(deadline_seconds, real_time_fraction * step_seconds);
}

}  // namespace igmpc::runtime
