// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "igmpc/planning/geolocation_prediction.h"

namespace igmpc {

/// False only if UAV `robot` of `problem` provably cannot observe target `target` at any step of
/// any plan of `steps` steps, whatever its rolls within the bank limit (the refiner is not held
/// to the roll options). An observation is made from a pose at most V dt steps from the root,
/// with the boresight tilted by at most the bank limit from nadir, so the target's estimate is
/// then within the footprint radius h tan(bank_limit + half_fov) of the UAV horizontally. The
/// UAV never enters a no-go zone that does not contain its root (nor gets nearer the centre of
/// one that does), so a footprint disc lying inside a zone is out of reach as well. The test is
/// conservative (true when in doubt: a view that reaches the horizon, round-off margins).
bool mayObserve(const GeolocationPrediction& problem, int robot, int target, int steps);

/// True if no plan of `steps` steps of `problem` can score above `score` under the
/// min-eigenvalue objective on information: some target whose prior smallest eigenvalue scores
/// at most `score` can be observed by no UAV (mayObserve), and a plan's objective is the minimum
/// over all targets, of which that one keeps its prior exactly. Refinement cannot pay then: a
/// plan that beats the seed's score does not exist. False for any other objective.
bool noPlanCanExceed(const GeolocationPrediction& problem, int steps, double score);

}  // namespace igmpc
