#include "igmpc/mission/geolocation_mission.h"

#include <chrono>
#include <cmath>
#include <map>

#include "igmpc/core/error.h"

namespace igmpc {
namespace {

std::vector<double> poseValues(const UavPose& pose) {
  return {pose.x, pose.y, pose.altitude, pose.heading, pose.roll};
}

std::vector<double> rowMajor(const Eigen::Matrix3d& matrix) {
  std::vector<double> values;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) values.push_back(matrix(r, c));
  }
  return values;
}

std::vector<ZoneRecord> zoneRecords(const SafeRegion& region) {
  std::vector<ZoneRecord> zones;
  for (const NoGoZone& zone : region.zones()) {
    zones.push_back({zone.feature, zone.centre.x(), zone.centre.y(), zone.radius});
  }
  return zones;
}

/// The joint control to apply: the plan's first, or, with no plan, each UAV's admissible option
/// closest to its current roll.
std::vector<double> firstControls(const GeolocationPlanningResult& result,
                                  const GeolocationPlannerConfig& config,
                                  const std::vector<UavPose>& poses) {
  if (!result.plan.empty()) return result.plan.controls.front();
  std::vector<double> controls;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    double best = config.uavs[i].roll_options.front();
    for (double option : config.uavs[i].roll_options) {
      if (std::abs(option - poses[i].roll) < std::abs(best - poses[i].roll)) best = option;
    }
    controls.push_back(best);
  }
  return controls;
}

}  // namespace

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

MissionRecord runGeolocationMission(const GeolocationMissionConfig& config,
                                    GeolocationRefiner* refiner,
                                    const ProgressCallback& progress) {
  const GeolocationPlanner planner(geolocationPlannerConfig(config), refiner);
  GeolocationSimulator simulator = geolocationSimulator(config);
  GeolocationBelief belief = initialGeolocationBelief(config);
  std::mt19937_64 random(MissionSeeds::from(config.seed).planner);
  std::map<int, const BearingElevationCamera*> cameras;
  for (std::size_t i = 0; i < config.uavs.size(); ++i) {
    cameras[config.uavs[i].id.value] = &planner.config().uavs[i].camera;
  }

  MissionRecord record;
  record.scenario = config.name;
  record.mission = "geolocation";
  record.strategy = strategyName(config.planner.strategy);
  record.horizon = config.planner.strategy == Strategy::kGreedy ? 1 : config.planner.horizon;
  record.options = config.uavs.empty() ? 0 : static_cast<int>(config.uavs[0].roll_options.size());
  record.seed = config.seed;
  record.steps = config.steps;
  record.step_seconds = config.step_seconds;
  record.matrix_kind = "information";
  record.area_min_x = config.area.min_corner.x();
  record.area_min_y = config.area.min_corner.y();
  record.area_max_x = config.area.max_corner.x();
  record.area_max_y = config.area.max_corner.y();
  for (const GeolocationUavConfig& uav : config.uavs) record.robots.push_back({uav.id, {}, {}, {}});
  for (const GeolocationTargetConfig& target : config.targets) {
    record.targets.push_back(
        {target.id, {target.position.x(), target.position.y(), target.position.z()}, {}, {}});
  }
  const Objective reported(config.objective_schedule.front().measure, MatrixKind::kInformation);
  record.final_objective_name = reported.name();

  auto recordState = [&](int step) {
    for (std::size_t i = 0; i < simulator.poses().size(); ++i) {
      record.robots[i].poses.push_back(poseValues(simulator.poses()[i]));
    }
    for (TargetTrack& track : record.targets) {
      const TargetBelief* target = belief.find(track.id);
      track.estimates.push_back(target == nullptr ? std::vector<double>{}
                                                  : std::vector<double>{target->estimate.x(),
                                                                        target->estimate.y(),
                                                                        target->estimate.z()});
    }
    const Objective objective = objectiveAt(config.objective_schedule, MatrixKind::kInformation,
                                            step);
    std::vector<Eigen::Matrix3d> blocks;
    for (const TargetBelief& target : belief.targets()) blocks.push_back(target.information);
    record.objective_names.push_back(objective.name());
    record.objective_values.push_back(objective.value(std::span<const Eigen::Matrix3d>(blocks)));
  };
  recordState(0);
  record.initial_zones = zoneRecords(planner.safeRegion(belief));

  for (int k = 0; k < config.steps; ++k) {
    const Objective objective = objectiveAt(config.objective_schedule, MatrixKind::kInformation, k);
    const auto start = Clock::now();
    const GeolocationPlanningResult result =
        planner.plan(simulator.poses(), belief, objective, random,
                     Deadline::in(config.planner.deadline_seconds));
    record.planning_seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    record.horizon_steps.push_back(result.plan.horizonSteps());
    record.horizon_doublings += result.plan.doublings;
    record.planner_timeouts += result.plan.status == PlannerStatus::kTimeout ? 1 : 0;
    record.infeasible_steps += result.plan.status == PlannerStatus::kInfeasible ? 1 : 0;
    record.refinements_tried += result.refinement_tried ? 1 : 0;
    record.refinements_accepted += result.refinement_accepted ? 1 : 0;

    const std::vector<double> controls = firstControls(result, planner.config(), simulator.poses());
    // The executed step must satisfy the constraints in force when it was planned.
    {
      const GeolocationPrediction check(planner.config().uavs, simulator.poses(), belief,
                                        planner.safeRegion(belief), objective,
                                        config.step_seconds, config.arc_samples);
      GeolocationPrediction::Node next;
      if (!check.expand(check.root(), controls, 1, &next)) ++record.constraint_violations;
    }
    for (std::size_t i = 0; i < controls.size(); ++i) record.robots[i].controls.push_back({controls[i]});

    simulator.advance(controls);
    const std::vector<CameraObservation> observations = simulator.observe();
    std::vector<InformationContribution> contributions;
    for (const CameraObservation& observation : observations) {
      record.observations.push_back({observation.step, observation.robot, observation.target,
                                     {observation.measurement(0), observation.measurement(1)}});
      const BearingElevationCamera& camera = *cameras.at(observation.robot.value);
      std::size_t robot_index = 0;
      while (config.uavs[robot_index].id != observation.robot) ++robot_index;
      const UavPose& pose = simulator.poses()[robot_index];
      if (!belief.contains(observation.target)) {
        belief.insert(InformationFilter::initialise(camera, observation.target, pose,
                                                    observation.measurement,
                                                    config.initialisation));
        continue;
      }
      contributions.push_back(InformationFilter::contribution(
          camera, observation.robot, observation.step, pose, belief.at(observation.target),
          observation.measurement));
    }
    belief = InformationFilter::fuse(belief, contributions);
    recordState(k + 1);
    if (progress) progress(k + 1, config.steps);
  }

  for (TargetTrack& track : record.targets) {
    if (const TargetBelief* target = belief.find(track.id)) {
      track.final_matrix = rowMajor(target->information);
    }
  }
  std::vector<Eigen::Matrix3d> blocks;
  for (const TargetBelief& target : belief.targets()) blocks.push_back(target.information);
  record.final_objective_value = reported.value(std::span<const Eigen::Matrix3d>(blocks));
  record.final_zones = zoneRecords(planner.safeRegion(belief));
  return record;
}

}  // namespace igmpc
