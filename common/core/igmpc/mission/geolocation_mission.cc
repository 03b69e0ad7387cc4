// SPDX-License-Identifier: Apache-2.0
#include "igmpc/mission/geolocation_mission.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "igmpc/core/error.h"
#include "igmpc/mission/geolocation_fusion_centre.h"
#include "igmpc/mission/geolocation_recorder.h"
#include "igmpc/mission/geolocation_step.h"

namespace igmpc {
namespace {}  // namespace

MissionSeeds MissionSeeds::from(std::uint64_t seed) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)};
  std::uint32_t words[6];
  sequence.generate(words, words + 6);
  auto join = [&](int i) { return (std::uint64_t{words[2 * i]} << 32) | words[2 * i + 1]; };
  return {join(0), join(1), join(2)};
}

GeolocationBelief initialGeolocationBelief(const GeolocationMissionConfig& config) {
  std::mt19937_64 random(MissionSeeds::from(config.seed).prior);
  std::normal_distribution<double> normal(0.0, 1.0);
  GeolocationBelief belief;
  for (const GeolocationTargetConfig& target : config.targets) {
    if (!target.known_at_start) continue;
    const Eigen::Vector3d stddev(target.prior_stddev_horizontal, target.prior_stddev_horizontal,
                                 target.prior_stddev_vertical);
    TargetBelief prior;
    prior.id = target.id;
    prior.estimate = target.position;
    for (int axis = 0; axis < 3; ++axis) prior.estimate(axis) += stddev(axis) * normal(random);
    prior.information = stddev.cwiseProduct(stddev).cwiseInverse().asDiagonal();
    belief.insert(prior);
  }
  return belief;
}

GeolocationPlannerConfig geolocationPlannerConfig(const GeolocationMissionConfig& config) {
  GeolocationPlannerConfig planner;
  for (const GeolocationUavConfig& uav : config.uavs) {
    planner.uavs.push_back(
        {UavModel(uav.model), BearingElevationCamera(uav.camera), uav.roll_options});
    planner.fixed_rolls.push_back(uav.fixed_roll);
  }
  planner.area = config.area;
  planner.safety_distance = config.safety_distance;
  planner.zone_shift_sigmas = config.zone_shift_sigmas;
  planner.step_seconds = config.step_seconds;
  planner.arc_samples = config.arc_samples;
  planner.settings = config.planner;
  return planner;
}

GeolocationSimulator geolocationSimulator(const GeolocationMissionConfig& config) {
  std::vector<SimulatedUav> uavs;
  for (const GeolocationUavConfig& uav : config.uavs) {
    uavs.push_back({uav.id, uav.model, uav.camera, uav.initial_pose});
  }
  std::vector<SimulatedTarget> targets;
  for (const GeolocationTargetConfig& target : config.targets) {
    targets.push_back({target.id, target.position});
  }
  return GeolocationSimulator(std::move(uavs), std::move(targets), config.step_seconds,
                              MissionSeeds::from(config.seed).simulator);
}

std::vector<std::string> startInsideZoneWarnings(const GeolocationMissionConfig& config) {
  const GeolocationPlanner planner(geolocationPlannerConfig(config));
  const SafeRegion region = planner.safeRegion(initialGeolocationBelief(config));
  std::vector<std::string> warnings;
  for (const GeolocationUavConfig& uav : config.uavs) {
    const Eigen::Vector2d start(uav.initial_pose.x, uav.initial_pose.y);
    for (const NoGoZone& zone : region.zones()) {
      if (!zone.contains(start)) continue;
      char text[256];
      std::snprintf(text, sizeof(text),
                    "UAV %d starts %.1f m inside the no-go zone of target %d (radius %.1f m "
                    "around its prior estimate): its first steps count as start-inside "
                    "violations",
                    uav.id.value, zone.radius - (start - zone.centre).norm(), zone.feature.value,
                    zone.radius);
      warnings.emplace_back(text);
    }
  }
  return warnings;
}

MissionRecord runGeolocationMission(const GeolocationMissionConfig& config,
                                    GeolocationRefiner* refiner, const ProgressCallback& progress,
                                    const std::atomic<bool>* stop) {
  GeolocationFusionCentre centre(config, refiner);
  GeolocationSimulator simulator = geolocationSimulator(config);
  centre.start(simulator.poses());
  for (int k = 0; k < config.steps; ++k) {
    if (stop != nullptr && stop->load()) break;  // finish() marks the record interrupted
    const std::vector<UavPose> poses = simulator.poses();
    GeolocationFusionCentre::PlannedStep planned =
        centre.plan(poses, config.planner.deadline_seconds);
    simulator.advance(planned.controls);
    GeolocationStepRecord record{k,
                                 poses,
                                 simulator.poses(),
                                 simulator.observe(),
                                 true,
                                 planningSummary(planned.result, planned.seconds),
                                 planned.budget_seconds};
    const TeamStepOutput team = centre.teamOutput(record.next_poses, record.observations);
    centre.advance(record, team);
    if (progress) progress(k + 1, config.steps);
  }
  return centre.finish();
}

}  // namespace igmpc
