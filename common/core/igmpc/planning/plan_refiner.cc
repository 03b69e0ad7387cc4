// SPDX-License-Identifier: Apache-2.0
#include "igmpc/planning/plan_refiner.h"

namespace igmpc {

std::string refinementStatusName(RefinementStatus status) {
  switch (status) {
    case RefinementStatus::kImproved:
      return "improved";
    case RefinementStatus::kNoImprovement:
      return "no_improvement";
    case RefinementStatus::kSkipped:
      return "skipped";
    case RefinementStatus::kDeadline:
      return "deadline";
    case RefinementStatus::kUnsupported:
      return "unsupported";
    case RefinementStatus::kFailed:
      return "failed";
  }
  return "unknown";
}

}  // namespace igmpc
