// SPDX-License-Identifier: Apache-2.0
#include "igmpc/mission/objective_schedule.h"

#include "igmpc/core/error.h"

namespace igmpc {

Objective objectiveAt(const std::vector<ObjectivePhase>& schedule, MatrixKind kind, int step) {
  if (schedule.empty() || schedule.front().from_step != 0) {
    throw InvalidArgument("objective schedule must start at step 0");
  }
  Measure measure = schedule.front().measure;
  for (const ObjectivePhase& phase : schedule) {
    if (phase.from_step <= step) measure = phase.measure;
  }
  return Objective(measure, kind);
}

}  // namespace igmpc
