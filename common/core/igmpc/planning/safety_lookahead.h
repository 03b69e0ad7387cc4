// SPDX-License-Identifier: Apache-2.0
#pragma once

namespace igmpc {

/// Recursive feasibility of SPLAM plans: a plan's last pose must leave the robot a way to keep
/// clear of every zone and the boundary for `decisions` more decisions of `hold_steps` steps
/// each (a cheap search over positions only). Without it a short-sighted plan can drive into a
/// pocket from which every option enters a zone. decisions = 0 switches it off. (The geolocation
/// planner ends every plan in a loiter instead: GeolocationPrediction::loiterClear.)
struct SafetyLookahead {
  int decisions = 3;   ///< Decisions searched beyond the plan's end; 0: no lookahead.
  int hold_steps = 4;  ///< Steps each of those decisions is held.
};

}  // namespace igmpc
