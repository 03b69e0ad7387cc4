// SPDX-License-Identifier: Apache-2.0
#include "igmpc/simulation/geolocation_simulator.h"

#include "igmpc/core/error.h"

namespace igmpc {

GeolocationSimulator::GeolocationSimulator(std::vector<SimulatedUav> uavs,
                                           std::vector<SimulatedTarget> targets,
                                           double step_seconds, std::uint64_t seed)
    : uavs_(std::move(uavs)),
      targets_(std::move(targets)),
      step_seconds_(step_seconds),
      random_(seed) {
  for (const SimulatedUav& uav : uavs_) {
    models_.emplace_back(uav.model);
    cameras_.emplace_back(uav.camera);
    poses_.push_back(uav.initial_pose);
  }
}

void GeolocationSimulator::advance(const std::vector<double>& roll_commands) {
  if (roll_commands.size() != uavs_.size()) {
    throw InvalidArgument("GeolocationSimulator::advance: one roll command per UAV expected");
  }
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    poses_[i] = models_[i].propagate(poses_[i], roll_commands[i], step_seconds_);
  }
  ++step_;
}

std::vector<CameraObservation> GeolocationSimulator::observe() {
  std::vector<CameraObservation> observations;
  std::normal_distribution<double> normal(0.0, 1.0);
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    const CameraParameters& camera = uavs_[i].camera;
    for (const SimulatedTarget& target : targets_) {
      if (!cameras_[i].visible(poses_[i], target.position)) continue;
      CameraObservation observation;
      observation.step = step_;
      observation.robot = uavs_[i].id;
      observation.target = target.id;
      observation.measurement = cameras_[i].observe(poses_[i], target.position);
      observation.measurement(0) += camera.bearing_stddev * normal(random_);
      observation.measurement(1) += camera.elevation_stddev * normal(random_);
      observations.push_back(observation);
    }
  }
  return observations;
}

}  // namespace igmpc
