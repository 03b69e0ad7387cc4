// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "igmpc/planning/geolocation_prediction.h"
#include "igmpc/planning/plan.h"

namespace igmpc {

/// How a refinement ended.
enum class RefinementStatus {
  kImproved,       ///< `controls` hold a plan whose true objective is strictly above the seed's.
  kNoImprovement,  ///< The solver ran to its end and found nothing better than the seed.
  kSkipped,        ///< No solve was run: no plan can beat the seed (a target that bounds the
                   ///< objective is out of every UAV's reach within the horizon), or the
                   ///< problem is larger than the refiner's bound on its cost.
  kDeadline,       ///< The deadline ended it; `controls` hold the best plan found before it,
                   ///< if one beat the seed.
  kUnsupported,    ///< An objective or problem the refiner does not handle; no solve was run.
  kFailed,         ///< The solver failed (an evaluation threw, the solver could not start).
};

/// "improved", "no_improvement", "skipped", "deadline", "unsupported" or "failed".
std::string refinementStatusName(RefinementStatus status);

/// What a refiner reports besides its controls.
struct RefinementOutcome {
  std::optional<std::vector<std::vector<double>>> controls;    ///< [step][robot]; none on failure.
  RefinementStatus status = RefinementStatus::kNoImprovement;  ///< How it ended.
  std::string solver_status;  ///< The solver's own word (for example Ipopt's return status).
  int iterations = 0;         ///< The solver's iterations.
  /// Calls of the problem's functions by the solver, and those of them that began after the
  /// deadline had passed (each of those ends its solve at once, so at most one per solve).
  int evaluations = 0;
  int late_evaluations = 0;  ///< Of `evaluations`, those that began after the deadline.
};

/// Continuous refinement of an EETS plan (Section 3.3.2), seeded by it. Implementations live
/// outside the core (Ipopt: common/refine/igmpc/refine). The caller accepts the result only if
/// its true objective, with every hard constraint, is at least as good as the seed's.
class GeolocationRefiner {
 public:
  GeolocationRefiner() = default;
  GeolocationRefiner(const GeolocationRefiner&) = delete;
  GeolocationRefiner& operator=(const GeolocationRefiner&) = delete;
  virtual ~GeolocationRefiner() = default;

  /// Returns by `deadline`, early enough for the caller to roll its controls out once and check
  /// them (GeolocationPrediction::rollout and viable) before the deadline.
  virtual RefinementOutcome refine(const GeolocationPrediction& problem, const Plan<double>& seed,
                                   const Deadline& deadline) = 0;
};

}  // namespace igmpc
