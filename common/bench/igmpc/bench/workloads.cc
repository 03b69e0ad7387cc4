// SPDX-License-Identifier: Apache-2.0
#include "igmpc/bench/workloads.h"

#include <map>
#include <stdexcept>
#include <variant>

#include "igmpc/core/angles.h"
#include "igmpc/mission/geolocation_step.h"
#include "igmpc/mission/objective_schedule.h"
#include "igmpc/planning/exhaustive_tree_search.h"
#include "igmpc/scenario/scenario.h"

namespace igmpc::bench {
std::string scenarioPath(const std::string& directory, const std::string& name) {
  return directory + "/" + name + ".textproto";
}

GeolocationMissionConfig paperGeolocation(const std::string& scenario_directory) {
  const Scenario scenario = loadScenario(scenarioPath(scenario_directory, "geolocation_paper"));
  return std::get<GeolocationMissionConfig>(scenario.mission);
}

GeolocationMissionConfig largerGeolocation(const std::string& scenario_directory) {
  GeolocationMissionConfig config = geolocationTeam(scenario_directory, 3, 10);
  config.name = "geolocation_n3_m10";
  return config;
}

GeolocationMissionConfig geolocationTeam(const std::string& scenario_directory, int robots,
                                         int targets) {
  struct Start {
    double x, y, heading_deg, altitude, fixed_roll_deg;
  };
  // After the paper's two UAVs: the third of largerGeolocation, then five more at their own
  // altitudes, near the edges of the working area and heading into it.
  static const std::vector<Start> kMoreUavs = {
      {-150.0, 300.0, -60.0, 160.0, 15.0}, {-500.0, -300.0, 45.0, 200.0, -20.0},
      {600.0, -300.0, 135.0, 250.0, 20.0}, {600.0, 700.0, -135.0, 300.0, -20.0},
      {-500.0, 700.0, -45.0, 350.0, 20.0}, {150.0, -450.0, 90.0, 500.0, -20.0}};
  // After the paper's three targets: the seven of largerGeolocation, then 30 more.
  static const std::vector<Eigen::Vector2d> kMoreTargets = {
      {200.0, -150.0},  {-250.0, 0.0},   {60.0, -220.0},   {250.0, 200.0},   {-150.0, -250.0},
      {0.0, 260.0},     {180.0, 0.0},    {-623.0, -463.0}, {-325.0, -87.0},  {-165.0, 136.0},
      {75.0, 559.0},    {359.0, 716.0},  {525.0, -410.0},  {-622.0, 231.0},  {-327.0, 559.0},
      {-212.0, 755.0},  {59.0, -366.0},  {324.0, -195.0},  {599.0, 148.0},   {-569.0, 836.0},
      {-385.0, -373.0}, {-78.0, -150.0}, {78.0, 145.0},    {404.0, 401.0},   {509.0, 806.0},
      {-565.0, -162.0}, {-439.0, 94.0},  {-210.0, 519.0},  {36.0, 803.0},    {381.0, -435.0},
      {624.0, -162.0},  {-638.0, 478.0}, {-381.0, 774.0},  {-163.0, -371.0}, {95.0, -83.0},
      {416.0, 158.0},   {525.0, 561.0}};
  GeolocationMissionConfig config = paperGeolocation(scenario_directory);
  const int paper_uavs = static_cast<int>(config.uavs.size());
  const int paper_targets = static_cast<int>(config.targets.size());
  if (robots < 1 || robots > paper_uavs + static_cast<int>(kMoreUavs.size())) {
    throw std::invalid_argument("geolocationTeam: robots must be in [1, 8]");
  }
  if (targets < 1 || targets > paper_targets + static_cast<int>(kMoreTargets.size())) {
    throw std::invalid_argument("geolocationTeam: targets must be in [1, 40]");
  }
  config.name = "geolocation_n" + std::to_string(robots) + "_m" + std::to_string(targets);
  const GeolocationUavConfig airframe = config.uavs.front();
  config.uavs.resize(std::min(robots, paper_uavs));
  for (int i = paper_uavs; i < robots; ++i) {
    const Start& start = kMoreUavs[i - paper_uavs];
    GeolocationUavConfig uav = airframe;
    uav.id = RobotId(i);
    uav.initial_pose.x = start.x;
    uav.initial_pose.y = start.y;
    uav.initial_pose.heading = degreesToRadians(start.heading_deg);
    uav.initial_pose.altitude = start.altitude;
    uav.fixed_roll = degreesToRadians(start.fixed_roll_deg);
    config.uavs.push_back(uav);
  }
  const GeolocationTargetConfig like = config.targets.front();
  config.targets.resize(std::min(targets, paper_targets));
  for (int k = paper_targets; k < targets; ++k) {
    GeolocationTargetConfig target = like;
    target.id = TargetId(k);
    const Eigen::Vector2d& position = kMoreTargets[k - paper_targets];
    target.position = Eigen::Vector3d(position.x(), position.y(), 0.0);
    config.targets.push_back(target);
  }
  return config;
}

SplamMissionConfig paperSplam(const std::string& scenario_directory) {
  const Scenario scenario = loadScenario(scenarioPath(scenario_directory, "splam_paper"));
  return std::get<SplamMissionConfig>(scenario.mission);
}

GeolocationWorkload::GeolocationWorkload(const GeolocationMissionConfig& config)
    : config_(config), centre_(config_), simulator_(geolocationSimulator(config_)) {
  centre_.start(simulator_.poses());
}

GeolocationPrediction GeolocationWorkload::problem() const {
  const Objective objective =
      objectiveAt(config_.objective_schedule, MatrixKind::kInformation, step());
  const GeolocationPlanner& planner = centre_.planner();
  return GeolocationPrediction(planner.config().uavs, simulator_.poses(), belief(),
                               planner.planningRegion(simulator_.poses(), belief()), objective,
                               config_.step_seconds, config_.arc_samples);
}

void GeolocationWorkload::advance(const Plan<double>& plan) {
  GeolocationPlanningResult result;
  result.plan = plan;
  const std::vector<UavPose> poses = simulator_.poses();
  simulator_.advance(centre_.planner().firstControls(result, poses));
  // The bench plans outside the centre: the step is recorded as not planned by it.
  const GeolocationStepRecord record{
      step(), poses, simulator_.poses(), simulator_.observe(), false, PlanningSummary{}, 0.0};
  centre_.advance(record, centre_.teamOutput(record.next_poses, record.observations));
}

SplamWorkload::SplamWorkload(const SplamMissionConfig& config)
    : config_(std::make_unique<SplamMissionConfig>(config)),
      world_(splamWorld(*config_)),
      robot_(std::make_unique<SplamRobotStep>(*config_)) {
  robot_->start(world_.observe(), world_.pose());
}

void SplamWorkload::warmUp(int features, int horizon, int max_steps) {
  TreeSearchOptions options;
  options.decisions = horizon;
  for (int k = 0; k < max_steps && mappedFeatures() < features; ++k) {
    const SplamPrediction prediction = problem();
    advance(ExhaustiveTreeSearch<SplamPrediction>(options).solve(prediction, Deadline::never()));
  }
}

void SplamWorkload::advance(const Plan<UnicycleControl>& plan) {
  const UnicycleControl control = robot_->controlOf(plan);
  world_.advance(control);
  robot_->advance(control, world_.observe(), world_.pose());
}

}  // namespace igmpc::bench
