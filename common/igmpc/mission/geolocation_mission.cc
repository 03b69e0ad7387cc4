#include "igmpc/mission/geolocation_mission.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "igmpc/core/error.h"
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
                                    GeolocationRefiner* refiner, const ProgressCallback& progress) {
  const GeolocationPlanner planner(geolocationPlannerConfig(config), refiner);
  GeolocationSimulator simulator = geolocationSimulator(config);
  GeolocationBelief belief = initialGeolocationBelief(config);
  std::mt19937_64 random(MissionSeeds::from(config.seed).planner);
  GeolocationRecorder recorder(config);
  recorder.recordState(0, simulator.poses(), belief);
  recorder.recordInitialZones(planner.safeRegion(belief));

  Plan<double> previous;  // the last step's plan (empty before the first)
  for (int k = 0; k < config.steps; ++k) {
    const Objective objective = objectiveAt(config.objective_schedule, MatrixKind::kInformation, k);
    const auto start = Clock::now();
    const GeolocationPlanningResult result =
        planner.plan(simulator.poses(), belief, objective, random,
                     Deadline::in(config.planner.deadline_seconds), &previous);
    previous = result.plan;
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    const std::vector<double> controls = planner.firstControls(result, simulator.poses());
    recorder.recordPlanning(result, seconds);
    recorder.recordConstraints(k, simulator.poses(), controls, planner.safeRegion(belief));
    recorder.recordDeadline(config.planner.deadline_seconds, seconds);
    recorder.recordControls(controls);

    simulator.advance(controls);
    const std::vector<CameraObservation> observations = simulator.observe();
    recorder.recordObservations(observations);
    std::vector<InformationContribution> contributions;
    std::vector<CameraObservation> detections;
    std::map<int, RobotView> views;
    for (std::size_t i = 0; i < config.uavs.size(); ++i) {
      const RobotId id = config.uavs[i].id;
      const BearingElevationCamera& camera = planner.config().uavs[i].camera;
      views[id.value] = {&camera, simulator.poses()[i]};
      std::vector<CameraObservation> own;
      for (const CameraObservation& observation : observations) {
        if (observation.robot == id) own.push_back(observation);
      }
      RobotStepOutput output = robotStepOutput(camera, simulator.poses()[i], belief, own);
      contributions.insert(contributions.end(), output.contributions.begin(),
                           output.contributions.end());
      detections.insert(detections.end(), output.detections.begin(), output.detections.end());
    }
    belief = fuseStep(belief, contributions, detections, views, config.initialisation);
    recorder.recordState(k + 1, simulator.poses(), belief);
    if (progress) progress(k + 1, config.steps);
  }
  return recorder.finish(belief, planner.safeRegion(belief));
}

}  // namespace igmpc
