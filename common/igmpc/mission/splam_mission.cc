#include "igmpc/mission/splam_mission.h"

#include <chrono>
#include <cmath>

#include "igmpc/planning/splam_prediction.h"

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

MissionRecord runSplamMission(const SplamMissionConfig& config, const ProgressCallback& progress) {
  const UnicycleModel motion(config.control_noise);
  const RangeBearingSensor sensor(config.sensor);
  const EkfSlam filter(motion, sensor);
  const MissionSeeds seeds = MissionSeeds::from(config.seed);
  SplamSimulator simulator(UnicycleModel(config.simulated_noise_scale * config.control_noise),
                           sensor, config.initial_pose, config.features, config.step_seconds,
                           seeds.simulator);
  std::mt19937_64 random(seeds.planner);
  std::vector<UnicycleControl> options;
  for (double turn_rate : config.turn_rate_options) options.push_back({config.velocity, turn_rate});
  const UnicycleControl fixed{config.velocity, config.fixed_turn_rate};
  // With no feasible option at all (a zone appeared around the robot, facing its centre), the
  // robot turns in place at its fastest option's rate: it goes no deeper and rotates until an
  // option leads out.
  double fastest_turn = 0.0;
  for (double turn_rate : config.turn_rate_options) {
    if (std::abs(turn_rate) > std::abs(fastest_turn)) fastest_turn = turn_rate;
  }
  const UnicycleControl escapeControl{0.0, fastest_turn != 0.0 ? std::abs(fastest_turn) : 0.5};

  SlamBelief belief;
  belief.mean = config.initial_pose;
  belief.covariance = config.initial_covariance;

  MissionRecord record;
  record.scenario = config.name;
  record.mission = "splam";
  record.strategy = strategyName(config.planner.strategy);
  record.horizon = config.planner.strategy == Strategy::kGreedy ? 1
                   : config.planner.strategy == Strategy::kMpc  ? config.planner.horizon
                                                                : 0;
  record.options = static_cast<int>(options.size());
  record.seed = config.seed;
  record.steps = config.steps;
  record.step_seconds = config.step_seconds;
  record.matrix_kind = "covariance";
  record.area_min_x = config.area.min_corner.x();
  record.area_min_y = config.area.min_corner.y();
  record.area_max_x = config.area.max_corner.x();
  record.area_max_y = config.area.max_corner.y();
  record.robots.push_back({config.robot, {}, {}, {}});
  for (const SimulatedFeature& feature : config.features) {
    record.targets.push_back({feature.id, {feature.position.x(), feature.position.y()}, {}, {}});
  }
  const Objective reported(Measure::kTracePerRow, MatrixKind::kCovariance);
  record.final_objective_name = reported.name();

  auto observeAndUpdate = [&]() {
    const std::vector<RangeBearingObservation> observations = simulator.observe();
    for (const RangeBearingObservation& observation : observations) {
      record.observations.push_back({simulator.step(),
                                     config.robot,
                                     observation.feature,
                                     {observation.measurement(0), observation.measurement(1)}});
    }
    belief = filter.update(belief, observations);
  };
  auto recordState = [&](int step) {
    const PlanarPose& truth = simulator.pose();
    record.robots[0].poses.push_back({truth(0), truth(1), truth(2)});
    record.robots[0].estimated_poses.push_back({belief.mean(0), belief.mean(1), belief.mean(2)});
    for (TargetTrack& track : record.targets) {
      const int index = belief.featureIndex(track.id);
      track.estimates.push_back(
          index < 0 ? std::vector<double>{}
                    : std::vector<double>{belief.feature(index).x(), belief.feature(index).y()});
    }
    const Objective objective =
        objectiveAt(config.objective_schedule, MatrixKind::kCovariance, step);
    record.objective_names.push_back(objective.name());
    record.objective_values.push_back(objective.value(belief.covariance));
  };

  observeAndUpdate();
  recordState(0);
  record.initial_zones = zoneRecords(splamSafeRegion(belief, config));
  Plan<UnicycleControl> plan;  // the last step's plan (empty before the first)
  for (int k = 0; k < config.steps; ++k) {
    const Objective objective = objectiveAt(config.objective_schedule, MatrixKind::kCovariance, k);
    const SplamPrediction problem(filter, belief, options, splamSafeRegion(belief, config),
                                  objective, config.step_seconds);
    const auto start = Clock::now();
    plan = planWithStrategy(problem, config.planner, std::span(&fixed, 1), random,
                            Deadline::in(config.planner.deadline_seconds), &plan);
    record.planning_seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    recordDeadline(config.planner.deadline_seconds, record.planning_seconds.back(), &record);
    record.horizon_steps.push_back(plan.horizonSteps());
    record.horizon_doublings += plan.doublings;
    record.planner_timeouts += plan.status == PlannerStatus::kTimeout ? 1 : 0;
    record.infeasible_steps += plan.status == PlannerStatus::kInfeasible ? 1 : 0;
    const UnicycleControl control = plan.empty() ? escapeControl : plan.controls.front().front();
    SplamPrediction::Node next;
    if (!problem.expand(problem.root(), std::span(&control, 1), 1, &next)) {
      ++record.constraint_violations;
    }
    record.robots[0].controls.push_back({control.velocity, control.turn_rate});

    simulator.advance(control);
    belief = filter.predict(belief, control, config.step_seconds);
    observeAndUpdate();
    recordState(k + 1);
    if (progress) progress(k + 1, config.steps);
  }

  for (TargetTrack& track : record.targets) {
    const int index = belief.featureIndex(track.id);
    if (index < 0) continue;
    const Eigen::Matrix2d block = belief.covariance.block<2, 2>(3 + 2 * index, 3 + 2 * index);
    track.final_matrix = {block(0, 0), block(0, 1), block(1, 0), block(1, 1)};
  }
  record.final_objective_value = reported.value(belief.covariance);
  record.final_zones = zoneRecords(splamSafeRegion(belief, config));
  return record;
}

}  // namespace igmpc
