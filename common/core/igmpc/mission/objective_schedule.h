// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "igmpc/objectives/objective.h"

namespace igmpc {

/// An objective that takes over from `from_step` on (Section 5.4: changing objectives).
struct ObjectivePhase {
  int from_step = 0;                          ///< The first step k it is in force.
  Measure measure = Measure::kMinEigenvalue;  ///< What it measures.
};

/// The objective in force at `step`: the last phase whose from_step <= step (phases sorted by
/// from_step; the first must start at 0).
Objective objectiveAt(const std::vector<ObjectivePhase>& schedule, MatrixKind kind, int step);

}  // namespace igmpc
