// SPDX-License-Identifier: Apache-2.0
#include "simulator/splam_simulator_node.h"

#include <algorithm>
#include <chrono>

#include "igmpc/core/error.h"
#include "igmpc/logging.h"
#include "igmpc/runtime/heartbeat_sender.h"
#include "igmpc/runtime/mission_ids.h"
#include "igmpc/runtime/stop_signal.h"

namespace igmpc::runtime {
SplamSimulatorNode::SplamSimulatorNode(const SplamMissionConfig& config,
                                       runtime::Transport& transport, SimulatorNodeOptions options)
    : config_(config),
      options_(options),
      simulator_(splamWorld(config)),  // runSplamMission's world
      endpoint_(transport, runtime::missionIds(config)),
      peers_(options.liveliness_timeout_seconds) {
  if (const std::string error = options_.validate(); !error.empty()) {
    throw InvalidArgument("SimulatorNodeOptions: " + error);
  }
}

bool SplamSimulatorNode::agentLive() const {
  return peers_.live(runtime::Role::kAgent, config_.robot, Clock::now(),
                     options_.liveliness_timeout_seconds);
}

void SplamSimulatorNode::handle(const runtime::Sample& sample, int current_step) {
  if (const auto* heartbeat = std::get_if<runtime::HeartbeatSample>(&sample)) {
    runtime::reportRival(peers_.record(*heartbeat, Clock::now()), *heartbeat, "simulator");
  } else if (const auto* command = std::get_if<runtime::UnicycleCommandSample>(&sample)) {
    if (command->robot != config_.robot) return;
    if (command->step < current_step) {
      ++report_.late_commands;
      return;
    }
    commands_[command->step] = command->control;
  }
}

void SplamSimulatorNode::pollOnce(Clock::time_point until, int current_step) {
  if (auto sample = endpoint_.next(std::min(until, Clock::now() + runtime::kPollPeriod))) {
    handle(*sample, current_step);
  }
}

void SplamSimulatorNode::publishStep(bool finished) {
  const int step = simulator_.step();
  const PlanarPose& pose = simulator_.pose();
  endpoint_.publish(runtime::PlanarPoseTruthSample{config_.robot, step, pose});
  endpoint_.publish(
      runtime::RangeBearingObservationsSample{config_.robot, step, simulator_.observe()});
  endpoint_.publish(runtime::StepClockSample{step, config_.steps, finished,
                                             options_.mode == runtime::StepMode::kRealTime});
  report_.poses.push_back({{pose(0), pose(1), pose(2)}});
}

SimulatorReport SplamSimulatorNode::run() {
  endpoint_.subscribe(runtime::Topic::kUnicycleCommand);
  endpoint_.subscribe(runtime::Topic::kHeartbeat);
  endpoint_.advertise(runtime::Topic::kStepClock);
  endpoint_.advertise(runtime::Topic::kPlanarPoseTruth);
  endpoint_.advertise(runtime::Topic::kRangeBearingObservations);
  runtime::HeartbeatSender heartbeat(
      endpoint_.transport(),
      {runtime::Role::kSimulator, RobotId(-1), 0, runtime::NodeState::kStarting, config_.name},
      options_.heartbeat_period_seconds);
  const Clock::time_point startup_deadline =
      Clock::now() + durationOf(options_.startup_timeout_seconds);
  const Clock::time_point earliest_start = Clock::now() + durationOf(options_.start_delay_seconds);
  auto agentSeen = [&] { return peers_.seen(runtime::Role::kAgent, config_.robot); };
  while (!runtime::stopRequested() && (!agentSeen() || Clock::now() < earliest_start) &&
         Clock::now() < std::max(startup_deadline, earliest_start)) {
    pollOnce(agentSeen() ? earliest_start : startup_deadline, 0);
  }
  if (!peers_.seen(runtime::Role::kAgent, config_.robot)) {
    log()->warn("simulator: the SPLAM agent did not appear; the robot repeats its control");
  }
  // The SPLAM simulator keeps no journal: restarted into a mission under way it would start the
  // world again at step 0 under an agent that is past it.
  const int agent_step = peers_.furthestRunningStep(runtime::Role::kSimulator);
  if (agent_step > 0) {
    throw InvalidArgument("the SPLAM mission is already at step " + std::to_string(agent_step) +
                          " (its agent says so): a restarted SPLAM simulator cannot go on from "
                          "there, and starting the world again at step 0 would mix two worlds. "
                          "Start a new mission");
  }
  log()->info("simulator: {} (splam) in {} mode, {} features, {} steps", config_.name,
              runtime::stepModeName(options_.mode), config_.features.size(), config_.steps);
  heartbeat.update(0, runtime::NodeState::kRunning);
  const Clock::time_point start = Clock::now();
  auto step_start = start;
  UnicycleControl previous{config_.velocity, config_.turn_rate_options.empty()
                                                 ? 0.0
                                                 : config_.turn_rate_options.front()};
  publishStep(config_.steps == 0);
  for (int k = 0; k < config_.steps && !runtime::stopRequested(); ++k) {
    const Clock::time_point tick = options_.mode == runtime::StepMode::kLockstep
                                       ? Clock::now() + durationOf(options_.command_timeout_seconds)
                                       : start + durationOf((k + 1) * config_.step_seconds);
    while (!runtime::stopRequested() && Clock::now() < tick) {
      if (options_.mode == runtime::StepMode::kLockstep &&
          (commands_.contains(k) || !agentLive())) {
        break;
      }
      pollOnce(tick, k);
    }
    if (runtime::stopRequested()) break;
    UnicycleControl control = previous;
    if (const auto command = commands_.find(k); command != commands_.end()) {
      control = command->second;
    } else {
      ++report_.missing_commands;
      report_.late_steps += options_.mode == runtime::StepMode::kRealTime && agentLive() ? 1 : 0;
      log()->warn("simulator: no command for step {}; repeating the previous control", k);
    }
    commands_.erase(k);
    previous = control;
    simulator_.advance(control);
    publishStep(k + 1 == config_.steps);
    log()->debug("simulator: step {} published", k + 1);
    const Clock::time_point now = Clock::now();
    report_.step_wall_seconds.push_back(std::chrono::duration<double>(now - step_start).count());
    step_start = now;
    report_.steps_done = k + 1;
    heartbeat.update(k + 1, runtime::NodeState::kRunning);
  }
  report_.completed = report_.steps_done == config_.steps;
  report_.stopped = runtime::stopRequested();
  heartbeat.update(report_.steps_done, report_.completed ? runtime::NodeState::kFinished
                                                         : runtime::NodeState::kStopping);
  if (report_.completed) {
    const Clock::time_point finish_deadline =
        Clock::now() + durationOf(options_.finish_timeout_seconds);
    while (!runtime::stopRequested() && agentLive() && Clock::now() < finish_deadline) {
      pollOnce(finish_deadline, config_.steps);
    }
  }
  report_.finish(endpoint_, peers_, std::chrono::milliseconds(2000));
  return report_;
}

}  // namespace igmpc::runtime
