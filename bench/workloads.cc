#include "workloads.h"

#include <map>
#include <stdexcept>
#include <variant>

#include "igmpc/core/angles.h"
#include "igmpc/mission/geolocation_step.h"
#include "igmpc/mission/objective_schedule.h"
#include "igmpc/planning/exhaustive_tree_search.h"
#include "igmpc/scenario/scenario.h"

namespace igmpc::bench {
namespace {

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

}  // namespace

std::string scenarioPath(const std::string& directory, const std::string& name) {
  return directory + "/" + name + ".textproto";
}

GeolocationMissionConfig paperGeolocation(const std::string& scenario_directory) {
  const Scenario scenario = loadScenario(scenarioPath(scenario_directory, "geolocation_paper"));
  return std::get<GeolocationMissionConfig>(scenario.mission);
}

GeolocationMissionConfig largerGeolocation(const std::string& scenario_directory) {
  GeolocationMissionConfig config = paperGeolocation(scenario_directory);
  config.name = "geolocation_n3_m10";
  GeolocationUavConfig third = config.uavs.front();
  third.id = RobotId(2);
  third.initial_pose.x = -150.0;
  third.initial_pose.y = 300.0;
  third.initial_pose.heading = degreesToRadians(-60.0);
  third.initial_pose.altitude = 160.0;
  third.fixed_roll = degreesToRadians(15.0);
  config.uavs.push_back(third);
  const std::vector<Eigen::Vector2d> more = {{200.0, -150.0}, {-250.0, 0.0},    {60.0, -220.0},
                                             {250.0, 200.0},  {-150.0, -250.0}, {0.0, 260.0},
                                             {180.0, 0.0}};
  GeolocationTargetConfig target = config.targets.front();
  for (std::size_t k = 0; k < more.size(); ++k) {
    target.id = TargetId(static_cast<int>(config.targets.size()));
    target.position = Eigen::Vector3d(more[k].x(), more[k].y(), 0.0);
    config.targets.push_back(target);
  }
  return config;
}

SplamMissionConfig paperSplam(const std::string& scenario_directory) {
  const Scenario scenario = loadScenario(scenarioPath(scenario_directory, "splam_paper"));
  return std::get<SplamMissionConfig>(scenario.mission);
}

GeolocationWorkload::GeolocationWorkload(const GeolocationMissionConfig& config)
    : config_(config),
      planner_(geolocationPlannerConfig(config)),
      simulator_(geolocationSimulator(config)),
      belief_(initialGeolocationBelief(config)) {}

GeolocationPrediction GeolocationWorkload::problem() const {
  const Objective objective =
      objectiveAt(config_.objective_schedule, MatrixKind::kInformation, step_);
  return GeolocationPrediction(planner_.config().uavs, simulator_.poses(), belief_,
                               planner_.safeRegion(belief_), objective, config_.step_seconds,
                               config_.arc_samples);
}

void GeolocationWorkload::advance(const Plan<double>& plan) {
  GeolocationPlanningResult result;
  result.plan = plan;
  const std::vector<double> controls = planner_.firstControls(result, simulator_.poses());
  simulator_.advance(controls);
  const std::vector<CameraObservation> observations = simulator_.observe();
  std::vector<InformationContribution> contributions;
  std::vector<CameraObservation> detections;
  std::map<int, RobotView> views;
  for (std::size_t i = 0; i < config_.uavs.size(); ++i) {
    const RobotId id = config_.uavs[i].id;
    const BearingElevationCamera& camera = planner_.config().uavs[i].camera;
    views[id.value] = {&camera, simulator_.poses()[i]};
    std::vector<CameraObservation> own;
    for (const CameraObservation& observation : observations) {
      if (observation.robot == id) own.push_back(observation);
    }
    RobotStepOutput output = robotStepOutput(camera, simulator_.poses()[i], belief_, own);
    contributions.insert(contributions.end(), output.contributions.begin(),
                         output.contributions.end());
    detections.insert(detections.end(), output.detections.begin(), output.detections.end());
  }
  belief_ = fuseStep(belief_, contributions, detections, views, config_.initialisation);
  ++step_;
}

SplamWorkload::SplamWorkload(const SplamMissionConfig& config)
    : config_(config),
      filter_(std::make_unique<EkfSlam>(UnicycleModel(config.control_noise),
                                        RangeBearingSensor(config.sensor))),
      simulator_(filter_->motion(), filter_->sensor(), config.initial_pose, config.features,
                 config.step_seconds, MissionSeeds::from(config.seed).simulator) {
  for (double turn_rate : config.turn_rate_options)
    options_.push_back({config.velocity, turn_rate});
  belief_.mean = config.initial_pose;
  belief_.covariance = config.initial_covariance;
  observeAndUpdate();
}

void SplamWorkload::observeAndUpdate() { belief_ = filter_->update(belief_, simulator_.observe()); }

SplamPrediction SplamWorkload::problem() const {
  const Objective objective =
      objectiveAt(config_.objective_schedule, MatrixKind::kCovariance, step_);
  return SplamPrediction(*filter_, belief_, options_, splamSafeRegion(belief_, config_), objective,
                         config_.step_seconds);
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
  const UnicycleControl control = plan.empty() ? options_.front() : plan.controls.front().front();
  simulator_.advance(control);
  belief_ = filter_->predict(belief_, control, config_.step_seconds);
  observeAndUpdate();
  ++step_;
}

}  // namespace igmpc::bench
