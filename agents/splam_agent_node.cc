#include "agents/splam_agent_node.h"

#include <algorithm>
#include <chrono>
#include <random>

#include "igmpc/core/error.h"
#include "igmpc/dds/heartbeat_sender.h"
#include "igmpc/dds/mission_ids.h"
#include "igmpc/dds/stop_signal.h"
#include "igmpc/logging.h"
#include "igmpc/planning/splam_prediction.h"

namespace igmpc::runtime {
SplamAgentNode::SplamAgentNode(const SplamMissionConfig& config, dds::Transport& transport,
                               AgentNodeOptions options)
    : config_(config),
      options_(options),
      endpoint_(transport, dds::missionIds(config)),
      peers_(options.liveliness_timeout_seconds) {
  if (const std::string error = options_.validate(); !error.empty()) {
    throw InvalidArgument("AgentNodeOptions: " + error);
  }
  if (options_.robot != config.robot) {
    throw InvalidArgument("agent: robot " + std::to_string(options_.robot.value) +
                          " is not the robot of SPLAM scenario " + config.name + " (" +
                          std::to_string(config.robot.value) + ")");
  }
  report_.robot = options_.robot;
}

void SplamAgentNode::handle(const dds::Sample& sample) {
  if (const auto* heartbeat = std::get_if<dds::HeartbeatSample>(&sample)) {
    dds::reportRival(peers_.record(*heartbeat, Clock::now()), *heartbeat, "agent");
  } else if (const auto* truth = std::get_if<dds::PlanarPoseTruthSample>(&sample)) {
    if (truth->robot == config_.robot) truths_[truth->step] = truth->pose;
  } else if (const auto* ranges = std::get_if<dds::RangeBearingObservationsSample>(&sample)) {
    if (ranges->robot == config_.robot) observations_[ranges->step] = ranges->observations;
  }
}

template <typename Done>
bool SplamAgentNode::waitFor(Done done, Clock::time_point until) {
  while (!done()) {
    if (dds::stopRequested() || Clock::now() >= until || simulatorGone()) return false;
    if (auto sample = endpoint_.next(std::min(until, Clock::now() + dds::kPollPeriod))) {
      handle(*sample);
    }
  }
  return true;
}

bool SplamAgentNode::simulatorGone() const {
  if (!peers_.seen(dds::Role::kSimulator)) {
    return Clock::now() - started_ > durationOf(options_.simulator_timeout_seconds);
  }
  return peers_.state(dds::Role::kSimulator) == dds::NodeState::kStopping ||
         !peers_.heardWithin(dds::Role::kSimulator, RobotId(-1), Clock::now(),
                             options_.simulator_timeout_seconds);
}

AgentReport SplamAgentNode::run() {
  started_ = Clock::now();
  for (dds::Topic topic : {dds::Topic::kPlanarPoseTruth, dds::Topic::kRangeBearingObservations,
                           dds::Topic::kHeartbeat}) {
    endpoint_.subscribe(topic);
  }
  endpoint_.advertise(dds::Topic::kUnicycleCommand);
  dds::HeartbeatSender heartbeat(
      endpoint_.transport(),
      {dds::Role::kAgent, options_.robot, 0, dds::NodeState::kRunning, config_.name},
      options_.heartbeat_period_seconds);

  // As runSplamMission (common/igmpc/mission/splam_mission.cc), step for step.
  const UnicycleModel motion(config_.control_noise);
  const RangeBearingSensor sensor(config_.sensor);
  const EkfSlam filter(motion, sensor);
  std::mt19937_64 random(MissionSeeds::from(config_.seed).planner);
  std::vector<UnicycleControl> options;
  for (double turn_rate : config_.turn_rate_options)
    options.push_back({config_.velocity, turn_rate});
  const UnicycleControl fixed{config_.velocity, config_.fixed_turn_rate};
  SlamBelief belief;
  belief.mean = config_.initial_pose;
  belief.covariance = config_.initial_covariance;

  MissionRecord& record = record_;
  record.scenario = config_.name;
  record.mission = "splam";
  record.strategy = strategyName(config_.planner.strategy);
  record.horizon = config_.planner.strategy == Strategy::kGreedy ? 1 : config_.planner.horizon;
  record.options = static_cast<int>(options.size());
  record.seed = config_.seed;
  record.steps = config_.steps;
  record.step_seconds = config_.step_seconds;
  record.matrix_kind = "covariance";
  record.area_min_x = config_.area.min_corner.x();
  record.area_min_y = config_.area.min_corner.y();
  record.area_max_x = config_.area.max_corner.x();
  record.area_max_y = config_.area.max_corner.y();
  record.robots.push_back({config_.robot, {}, {}, {}});
  for (const SimulatedFeature& feature : config_.features) {
    record.targets.push_back({feature.id, {feature.position.x(), feature.position.y()}, {}, {}});
  }
  const Objective reported(Measure::kTracePerRow, MatrixKind::kCovariance);
  record.final_objective_name = reported.name();

  auto observeAndUpdate = [&](int step) {
    endpoint_.validator().setOldestStep(dds::Topic::kRangeBearingObservations, step);
    endpoint_.validator().setOldestStep(dds::Topic::kPlanarPoseTruth, step);
    while (!dds::stopRequested() && !simulatorGone()) {
      if (waitFor([&] { return observations_.contains(step) && truths_.contains(step); },
                  Clock::now() + std::chrono::seconds(1))) {
        break;
      }
    }
    if (!observations_.contains(step) || !truths_.contains(step)) return false;
    const std::vector<RangeBearingObservation>& observations = observations_.at(step);
    for (const RangeBearingObservation& observation : observations) {
      record.observations.push_back({step,
                                     config_.robot,
                                     observation.feature,
                                     {observation.measurement(0), observation.measurement(1)}});
    }
    belief = filter.update(belief, observations);
    return true;
  };
  auto recordState = [&](int step) {
    const PlanarPose& truth = truths_.at(step);
    record.robots[0].poses.push_back({truth(0), truth(1), truth(2)});
    record.robots[0].estimated_poses.push_back({belief.mean(0), belief.mean(1), belief.mean(2)});
    for (TargetTrack& track : record.targets) {
      const int index = belief.featureIndex(track.id);
      track.estimates.push_back(
          index < 0 ? std::vector<double>{}
                    : std::vector<double>{belief.feature(index).x(), belief.feature(index).y()});
    }
    const Objective objective =
        objectiveAt(config_.objective_schedule, MatrixKind::kCovariance, step);
    record.objective_names.push_back(objective.name());
    record.objective_values.push_back(objective.value(belief.covariance));
    observations_.erase(step);
    truths_.erase(step);
  };

  log()->info("agent {} (splam): {} in {} mode", options_.robot.value, config_.name,
              dds::stepModeName(options_.mode));
  if (observeAndUpdate(0)) {
    recordState(0);
    record.initial_zones = zoneRecords(splamSafeRegion(belief, config_));
    Plan<UnicycleControl> plan;  // the last step's plan (empty before the first), as igmpc run
    for (int k = 0; k < config_.steps; ++k) {
      heartbeat.update(k, dds::NodeState::kRunning);
      const Objective objective =
          objectiveAt(config_.objective_schedule, MatrixKind::kCovariance, k);
      const SplamPrediction problem(filter, belief, options, splamSafeRegion(belief, config_),
                                    objective, config_.step_seconds);
      double budget = config_.planner.deadline_seconds;
      if (options_.mode == dds::StepMode::kRealTime) {
        budget = std::min(budget, options_.real_time_plan_fraction * config_.step_seconds);
      }
      const auto start = Clock::now();
      plan = planWithStrategy(problem, config_.planner, std::span(&fixed, 1), random,
                              Deadline::in(budget), &plan);
      record.planning_seconds.push_back(
          std::chrono::duration<double>(Clock::now() - start).count());
      recordDeadline(budget, record.planning_seconds.back(), &record);
      record.horizon_steps.push_back(plan.horizonSteps());
      record.horizon_doublings += plan.doublings;
      record.planner_timeouts += plan.status == PlannerStatus::kTimeout ? 1 : 0;
      record.infeasible_steps += plan.status == PlannerStatus::kInfeasible ? 1 : 0;
      const UnicycleControl control =
          plan.empty() ? options.front() : plan.controls.front().front();
      SplamPrediction::Node next;
      const bool feasible = problem.expand(problem.root(), std::span(&control, 1), 1, &next);
      if (!feasible) ++record.constraint_violations;
      record.robots[0].controls.push_back({control.velocity, control.turn_rate});
      endpoint_.publish(dds::UnicycleCommandSample{config_.robot, k, control});
      report_.steps.push_back({k, control.turn_rate, false, feasible, true, 0, 0});

      belief = filter.predict(belief, control, config_.step_seconds);
      if (!observeAndUpdate(k + 1)) break;
      recordState(k + 1);
      report_.steps_done = k + 1;
    }
  }
  report_.completed = report_.steps_done == config_.steps && !dds::stopRequested();
  if (report_.completed) {
    for (TargetTrack& track : record.targets) {
      const int index = belief.featureIndex(track.id);
      if (index < 0) continue;
      const Eigen::Matrix2d block = belief.covariance.block<2, 2>(3 + 2 * index, 3 + 2 * index);
      track.final_matrix = {block(0, 0), block(0, 1), block(1, 0), block(1, 1)};
    }
    record.final_objective_value = reported.value(belief.covariance);
    record.final_zones = zoneRecords(splamSafeRegion(belief, config_));
  }
  report_.stopped = dds::stopRequested();
  heartbeat.update(report_.steps_done,
                   report_.completed ? dds::NodeState::kFinished : dds::NodeState::kStopping);
  endpoint_.transport().flush(report_.completed ? std::chrono::milliseconds(5000)
                                                : std::chrono::milliseconds(500));
  report_.counts = endpoint_.counts();
  report_.drops = endpoint_.drops();
  log()->info("agent {} (splam): {} of {} steps", options_.robot.value, report_.steps_done,
              config_.steps);
  return report_;
}

}  // namespace igmpc::runtime
