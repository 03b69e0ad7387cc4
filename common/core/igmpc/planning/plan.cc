// SPDX-License-Identifier: Apache-2.0
#include "igmpc/planning/plan.h"

#include <algorithm>

namespace igmpc {

std::string plannerStatusName(PlannerStatus status) {
  switch (status) {
    case PlannerStatus::kExactSolution:
      return "exact";
    case PlannerStatus::kApproximateSolution:
      return "approximate";
    case PlannerStatus::kTimeout:
      return "timeout";
    case PlannerStatus::kInfeasible:
      return "infeasible";
  }
  return "unknown";
}

Deadline Deadline::in(double seconds) {
  if (!(seconds < 1e9)) return never();
  Deadline deadline;
  deadline.at = Clock::now() + durationOf(seconds);
  return deadline;
}

double Deadline::secondsLeft() const {
  if (at == Clock::time_point::max()) return std::numeric_limits<double>::infinity();
  return std::chrono::duration<double>(at - Clock::now()).count();
}

Deadline Deadline::earlier(double seconds) const {
  if (at == Clock::time_point::max()) return *this;
  Deadline moved = *this;
  moved.at = at - durationOf(seconds);
  return moved;
}

}  // namespace igmpc
