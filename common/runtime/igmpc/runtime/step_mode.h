// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <string_view>

namespace igmpc::runtime {

/// How the distributed mission advances.
enum class StepMode {
  /// The simulator advances step k + 1 only when every live agent's command for step k arrived
  /// (or the step deadline passed): deterministic, the same run as `igmpc run`.
  kLockstep,
  /// A fixed period (the scenario's step length); late plans are replaced by the agents'
  /// fallback, late steps are counted.
  kRealTime,
};

std::string_view stepModeName(StepMode mode);
/// Parses "lockstep" or "realtime"; throws InvalidArgument otherwise.
StepMode parseStepMode(const std::string& text);

/// How long a step's planning may take [s]: the scenario's planner deadline, and in real time
/// also no more than `real_time_fraction` of the step (the rest carries the plan to the robots).
double planningBudgetSeconds(StepMode mode, double deadline_seconds, double real_time_fraction,
                             double step_seconds);

}  // namespace igmpc::runtime
