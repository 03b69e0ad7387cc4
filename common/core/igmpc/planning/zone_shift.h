// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "igmpc/estimation/geolocation_belief.h"
#include "igmpc/planning/geolocation_prediction.h"

namespace igmpc {

/// How far the next update can plausibly move each target's no-go zone, so that the planner can
/// keep clear of the zone the next observation produces and not only of today's (Assumption II
/// predicts zero innovations; the real ones move the estimate).
///
/// Under the linearised Gaussian model an update with information A moves the estimate by
/// dx = I+^-1 H^T R^-1 mu, whose covariance is P - (I + A)^-1 (P = I^-1): the covariance the
/// update removes. A is bounded in the Loewner order by the sum of H^T R^-1 H over every UAV
/// and every roll it can fly this step (its options and a sweep of its admissible range), so
/// the horizontal shift's largest standard deviation is at most
///   sigma_j = sqrt(lambda_max([P_j - (I_j + A_j)^-1]_xy)),
/// 0 for a target no UAV can see after one step. The zone after the update (centre moved by dx,
/// radius never larger: information only grows) lies inside today's zone widened by
/// kappa sigma_j whenever |dx_xy| <= kappa sigma_j, which has probability at least
/// 1 - exp(-kappa^2 / 2) (the chi-square bound with 2 degrees of freedom): 98.9% for kappa = 3.
/// One entry per target of `belief`, in its order [m].
std::vector<double> nextUpdateShiftStddev(const std::vector<PlanningUav>& uavs,
                                          const std::vector<UavPose>& poses,
                                          const GeolocationBelief& belief, double step_seconds);

/// `region`'s zones, each widened by `sigmas` times its target's shift (nextUpdateShiftStddev,
/// same order as the zones), but never over a UAV now outside the zone: a widened zone ends just
/// short of the nearest UAV, so no UAV starts a plan inside a zone it is not inside of (the
/// planner would otherwise have to escape from what is only a margin). The area is unchanged.
SafeRegion widenedForNextUpdate(const SafeRegion& region, const std::vector<double>& shift_stddev,
                                double sigmas, const std::vector<UavPose>& poses);

}  // namespace igmpc
