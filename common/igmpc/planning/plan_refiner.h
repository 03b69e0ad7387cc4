#pragma once

#include <optional>
#include <string>
#include <vector>

#include "igmpc/planning/geolocation_prediction.h"
#include "igmpc/planning/plan.h"

namespace igmpc {

/// What a refiner reports besides its controls.
struct RefinementOutcome {
  std::optional<std::vector<std::vector<double>>> controls;  ///< [step][robot]; none on failure.
  std::string solver_status;  ///< The solver's own word (for example Ipopt's return status).
  int iterations = 0;
};

/// Continuous refinement of an EETS plan (Section 3.3.2), seeded by it. Implementations live
/// outside the core (Ipopt: common/igmpc/refine). The caller accepts the result only if its true
/// objective, with every hard constraint, is at least as good as the seed's.
class GeolocationRefiner {
 public:
  GeolocationRefiner() = default;
  GeolocationRefiner(const GeolocationRefiner&) = delete;
  GeolocationRefiner& operator=(const GeolocationRefiner&) = delete;
  virtual ~GeolocationRefiner() = default;

  virtual RefinementOutcome refine(const GeolocationPrediction& problem, const Plan<double>& seed,
                                   const Deadline& deadline) = 0;
};

}  // namespace igmpc
