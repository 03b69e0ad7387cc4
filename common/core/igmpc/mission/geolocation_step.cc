// SPDX-License-Identifier: Apache-2.0
#include "igmpc/mission/geolocation_step.h"

#include <algorithm>
#include <string>

#include "igmpc/core/error.h"

namespace igmpc {

RobotStepOutput robotStepOutput(const BearingElevationCamera& camera, const UavPose& pose,
                                const GeolocationBelief& belief,
                                const std::vector<CameraObservation>& observations) {
  RobotStepOutput output;
  for (const CameraObservation& observation : observations) {
    if (const TargetBelief* target = belief.find(observation.target)) {
      output.contributions.push_back(InformationFilter::contribution(
          camera, observation.robot, observation.step, pose, *target, observation.measurement));
    } else {
      output.detections.push_back(observation);
    }
  }
  return output;
}

GeolocationBelief fuseStep(const GeolocationBelief& belief,
                           const std::vector<InformationContribution>& contributions,
                           std::vector<CameraObservation> detections,
                           const std::map<RobotId, RobotView>& robots,
                           const TargetInitialisation& initialisation) {
  std::sort(detections.begin(), detections.end(),
            [](const CameraObservation& a, const CameraObservation& b) {
              return a.target != b.target ? a.target < b.target : a.robot < b.robot;
            });
  GeolocationBelief initialised = belief;
  std::vector<InformationContribution> all = contributions;
  for (const CameraObservation& detection : detections) {
    const auto robot = robots.find(detection.robot);
    if (robot == robots.end() || robot->second.camera == nullptr) {
      throw InvalidArgument("fuseStep: detection from unknown robot " +
                            std::to_string(detection.robot.value));
    }
    const RobotView& view = robot->second;
    if (!initialised.contains(detection.target)) {
      initialised.insert(InformationFilter::initialise(*view.camera, detection.target, view.pose,
                                                       detection.measurement, initialisation));
      continue;
    }
    all.push_back(InformationFilter::contribution(*view.camera, detection.robot, detection.step,
                                                  view.pose, initialised.at(detection.target),
                                                  detection.measurement));
  }
  // Sum in a canonical order so every arrival order gives the same rounding.
  std::sort(all.begin(), all.end(),
            [](const InformationContribution& a, const InformationContribution& b) {
              return a.target != b.target ? a.target < b.target : a.robot < b.robot;
            });
  return InformationFilter::fuse(initialised, all);
}

}  // namespace igmpc
