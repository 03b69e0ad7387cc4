// SPDX-License-Identifier: Apache-2.0
#include "igmpc/mission/splam_mission.h"

#include "igmpc/mission/splam_robot_step.h"

namespace igmpc {

SafeRegion splamSafeRegion(const SlamBelief& belief, const SplamMissionConfig& config) {
  std::vector<NoGoZone> zones;
  for (std::size_t k = 0; k < belief.features.size(); ++k) {
    const int row = 3 + 2 * static_cast<int>(k);
    zones.push_back(
        NoGoZone::fromCovariance(belief.features[k], belief.feature(static_cast<int>(k)),
                                 belief.covariance.block<2, 2>(row, row), config.safety_distance));
  }
  return SafeRegion(config.area, std::move(zones));
}

SplamSimulator splamWorld(const SplamMissionConfig& config) {
  return SplamSimulator(UnicycleModel(config.simulated_noise_scale * config.control_noise),
                        RangeBearingSensor(config.sensor), config.initial_pose, config.features,
                        config.step_seconds, MissionSeeds::from(config.seed).simulator);
}

MissionRecord runSplamMission(const SplamMissionConfig& config, const ProgressCallback& progress,
                              const std::atomic<bool>* stop) {
  SplamSimulator simulator = splamWorld(config);
  SplamRobotStep robot(config);
  robot.start(simulator.observe(), simulator.pose());
  for (int k = 0; k < config.steps; ++k) {
    if (stop != nullptr && stop->load()) break;  // finish() marks the record interrupted
    const UnicycleControl control = robot.plan(config.planner.deadline_seconds);
    simulator.advance(control);
    const std::vector<RangeBearingObservation> observations = simulator.observe();
    robot.advance(control, observations, simulator.pose());
    if (progress) progress(k + 1, config.steps);
  }
  return robot.finish();
}

}  // namespace igmpc
