// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <map>
#include <vector>

#include "igmpc/estimation/information_filter.h"
#include "igmpc/simulation/geolocation_simulator.h"

namespace igmpc {

/// What one robot makes of its observations of one step: contributions for targets already in
/// the fused belief (linearised at the fused estimates, eq. 17), and detections of targets the
/// belief does not hold yet, which only the fusion centre can initialise.
struct RobotStepOutput {
  std::vector<InformationContribution> contributions;  ///< For targets the belief holds (eq. 17).
  std::vector<CameraObservation> detections;           ///< Of targets it does not hold yet.
};

/// The agent's share of eqs. 16-17 for one robot and step.
RobotStepOutput robotStepOutput(const BearingElevationCamera& camera, const UavPose& pose,
                                const GeolocationBelief& belief,
                                const std::vector<CameraObservation>& observations);

/// The robot's camera and pose at the step, as the fusion centre knows them.
struct RobotView {
  const BearingElevationCamera* camera = nullptr;  ///< The robot's camera (not owned).
  UavPose pose;                                    ///< Its pose at the step.
};

/// The fusion centre's step: every undetected target is initialised from its detection by the
/// lowest robot id; other detections of it in the same step become contributions linearised at
/// that initial estimate; then all contributions are fused (eq. 16). Deterministic for any
/// arrival order of `contributions` and `detections`.
GeolocationBelief fuseStep(const GeolocationBelief& belief,
                           const std::vector<InformationContribution>& contributions,
                           std::vector<CameraObservation> detections,
                           const std::map<RobotId, RobotView>& robots,
                           const TargetInitialisation& initialisation);

}  // namespace igmpc
