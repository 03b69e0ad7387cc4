// SPDX-License-Identifier: Apache-2.0
#include "agents/splam_agent_node.h"

#include <algorithm>
#include <chrono>
#include <random>

#include "igmpc/core/error.h"
#include "igmpc/dds/heartbeat_sender.h"
#include "igmpc/dds/mission_ids.h"
#include "igmpc/dds/stop_signal.h"
#include "igmpc/logging.h"
#include "igmpc/mission/splam_robot_step.h"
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
  return peers_.simulatorGone(started_, options_.simulator_timeout_seconds);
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

  // The same step object as runSplamMission (igmpc run), fed from the simulator's topics.
  SplamRobotStep robot(config_);
  // Waits for the observations and the true pose of `step`; false if they never came.
  auto awaitStep = [&](int step) {
    endpoint_.validator().setOldestStep(dds::Topic::kRangeBearingObservations, step);
    endpoint_.validator().setOldestStep(dds::Topic::kPlanarPoseTruth, step);
    auto arrived = [&] { return observations_.contains(step) && truths_.contains(step); };
    while (!dds::stopRequested() && !simulatorGone()) {
      if (waitFor(arrived, Clock::now() + std::chrono::seconds(1))) break;
    }
    return arrived();
  };
  auto forget = [&](int step) {
    observations_.erase(step);
    truths_.erase(step);
  };

  log()->info("agent {} (splam): {} in {} mode", options_.robot.value, config_.name,
              dds::stepModeName(options_.mode));
  if (awaitStep(0)) {
    robot.start(observations_.at(0), truths_.at(0));
    forget(0);
    for (int k = 0; k < config_.steps; ++k) {
      heartbeat.update(k, dds::NodeState::kRunning);
      const double budget =
          dds::planningBudgetSeconds(options_.mode, config_.planner.deadline_seconds,
                                     options_.real_time_plan_fraction, config_.step_seconds);
      const UnicycleControl control = robot.plan(budget);
      endpoint_.publish(dds::UnicycleCommandSample{config_.robot, k, control});
      report_.steps.push_back(
          {k, control.turn_rate, false, robot.lastControlFeasible(), true, 0, 0});
      if (!awaitStep(k + 1)) break;
      robot.advance(control, observations_.at(k + 1), truths_.at(k + 1));
      forget(k + 1);
      report_.steps_done = k + 1;
    }
  }
  report_.completed = report_.steps_done == config_.steps && !dds::stopRequested();
  // Stopped (SIGINT/SIGTERM): the steps done so far, marked interrupted.
  if (report_.completed || dds::stopRequested()) record_ = robot.finish();
  report_.stopped = dds::stopRequested();
  heartbeat.update(report_.steps_done,
                   report_.completed ? dds::NodeState::kFinished : dds::NodeState::kStopping);
  report_.finish(endpoint_, peers_, std::chrono::milliseconds(5000));
  log()->info("agent {} (splam): {} of {} steps", options_.robot.value, report_.steps_done,
              config_.steps);
  return report_;
}

}  // namespace igmpc::runtime
