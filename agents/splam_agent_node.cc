// SPDX-License-Identifier: Apache-2.0
#include "agents/splam_agent_node.h"

#include <algorithm>
#include <chrono>
#include <random>

#include "igmpc/core/error.h"
#include "igmpc/logging.h"
#include "igmpc/mission/splam_robot_step.h"
#include "igmpc/planning/splam_prediction.h"
#include "igmpc/runtime/mission_ids.h"
#include "igmpc/runtime/stop_signal.h"

namespace igmpc::runtime {
SplamAgentNode::SplamAgentNode(const SplamMissionConfig& config, runtime::Transport& transport,
                               AgentNodeOptions options)
    : config_(config),
      options_(options),
      endpoint_(transport, runtime::missionIds(config)),
      peers_(options.liveliness_timeout_seconds),
      lifecycle_(endpoint_, peers_, options.lifecycle(config.name),
                 [this](const runtime::Sample& sample) { handle(sample); }) {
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

void SplamAgentNode::handle(const runtime::Sample& sample) {
  if (const auto* truth = std::get_if<runtime::PlanarPoseTruthSample>(&sample)) {
    if (truth->robot == config_.robot) truths_[truth->step] = truth->pose;
  } else if (const auto* ranges = std::get_if<runtime::RangeBearingObservationsSample>(&sample)) {
    if (ranges->robot == config_.robot) observations_[ranges->step] = ranges->observations;
  }
}

bool SplamAgentNode::awaitStep(int step) {
  endpoint_.validator().setOldestStep(runtime::Topic::kRangeBearingObservations, step);
  endpoint_.validator().setOldestStep(runtime::Topic::kPlanarPoseTruth, step);
  const auto arrived = [&] { return observations_.contains(step) && truths_.contains(step); };
  // What already arrived is used even after a stop request.
  return arrived() || lifecycle_.awaitStepData(arrived);
}

void SplamAgentNode::forget(int step) {
  observations_.erase(step);
  truths_.erase(step);
}

AgentReport SplamAgentNode::run() {
  lifecycle_.start({runtime::Topic::kPlanarPoseTruth, runtime::Topic::kRangeBearingObservations},
                   {runtime::Topic::kUnicycleCommand});
  // The same step object as runSplamMission (igmpc run), fed from the simulator's topics.
  SplamRobotStep robot(config_);
  log()->info("agent {} (splam): {} in {} mode", options_.robot.value, config_.name,
              runtime::stepModeName(options_.mode));
  if (awaitStep(0)) {
    robot.start(observations_.at(0), truths_.at(0));
    forget(0);
    for (int k = 0; k < config_.steps; ++k) {
      lifecycle_.step(k);
      const double budget =
          runtime::planningBudgetSeconds(options_.mode, config_.planner.deadline_seconds,
                                         options_.real_time_plan_fraction, config_.step_seconds);
      const UnicycleControl control = robot.plan(budget);
      endpoint_.publish(runtime::UnicycleCommandSample{config_.robot, k, control});
      report_.steps.push_back(
          {k, control.turn_rate, false, robot.lastControlFeasible(), true, 0, 0});
      if (!awaitStep(k + 1)) break;
      robot.advance(control, observations_.at(k + 1), truths_.at(k + 1));
      forget(k + 1);
      report_.steps_done = k + 1;
    }
  }
  lifecycle_.end(report_, report_.steps_done == config_.steps && !runtime::stopRequested(),
                 {.completed_flush = std::chrono::milliseconds(5000)});
  // Stopped (SIGINT/SIGTERM): the steps done so far, marked interrupted.
  if (report_.completed || report_.stopped) record_ = robot.finish();
  log()->info("agent {} (splam): {} of {} steps", options_.robot.value, report_.steps_done,
              config_.steps);
  return report_;
}

}  // namespace igmpc::runtime
