// SPDX-License-Identifier: Apache-2.0
#include "simulator/splam_simulator_node.h"

#include <algorithm>
#include <chrono>

#include "igmpc/core/error.h"
#include "igmpc/logging.h"
#include "igmpc/runtime/mission_ids.h"
#include "igmpc/runtime/step_ticker.h"
#include "igmpc/runtime/stop_signal.h"

namespace igmpc::runtime {
SplamSimulatorNode::SplamSimulatorNode(const SplamMissionConfig& config,
                                       runtime::Transport& transport, SimulatorNodeOptions options)
    : config_(config),
      options_(options),
      simulator_(splamWorld(config)),  // runSplamMission's world
      endpoint_(transport, runtime::missionIds(config)),
      peers_(options.liveliness_timeout_seconds),
      lifecycle_(endpoint_, peers_, options.lifecycle(config.name),
                 [this](const runtime::Sample& sample) { handle(sample); }) {
  if (const std::string error = options_.validate(); !error.empty()) {
    throw InvalidArgument("SimulatorNodeOptions: " + error);
  }
  if (options_.wait_for_viewer || options_.expect_standby) {
    throw InvalidArgument(std::string("SimulatorNodeOptions: ") +
                          (options_.wait_for_viewer ? "wait_for_viewer" : "expect_standby") +
                          ": geolocation missions only");
  }
}

bool SplamSimulatorNode::agentLive() const {
  return lifecycle_.live({runtime::Role::kAgent, config_.robot});
}

void SplamSimulatorNode::handle(const runtime::Sample& sample) {
  if (const auto* command = std::get_if<runtime::UnicycleCommandSample>(&sample)) {
    if (command->robot != config_.robot) return;
    if (command->step < simulator_.step()) {
      ++report_.late_commands;
      return;
    }
    commands_[command->step] = command->control;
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

void SplamSimulatorNode::awaitAgent() {
  // (The SPLAM simulator does not rejoin the domain at start-up.)
  runtime::StartupHandshake handshake(
      lifecycle_, peers_,
      {.needed = {{runtime::Role::kAgent, config_.robot}}, .rejoin_after_seconds = 0.0});
  handshake.awaitEveryone(durationOf(options_.start_delay_seconds),
                          durationOf(options_.startup_timeout_seconds));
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
}

UnicycleControl SplamSimulatorNode::controlOf(int k, const UnicycleControl& previous) {
  UnicycleControl control = previous;
  if (const auto command = commands_.find(k); command != commands_.end()) {
    control = command->second;
  } else {
    ++report_.missing_commands;
    report_.late_steps += options_.mode == runtime::StepMode::kRealTime && agentLive() ? 1 : 0;
    log()->warn("simulator: no command for step {}; repeating the previous control", k);
  }
  commands_.erase(k);
  return control;
}

SimulatorReport SplamSimulatorNode::run() {
  lifecycle_.start({runtime::Topic::kUnicycleCommand},
                   {runtime::Topic::kStepClock, runtime::Topic::kPlanarPoseTruth,
                    runtime::Topic::kRangeBearingObservations});
  awaitAgent();
  log()->info("simulator: {} (splam) in {} mode, {} features, {} steps", config_.name,
              runtime::stepModeName(options_.mode), config_.features.size(), config_.steps);
  lifecycle_.step(0);
  runtime::StepTicker ticker(options_.mode, config_.step_seconds, 0,
                             options_.command_timeout_seconds);
  UnicycleControl previous{config_.velocity, config_.turn_rate_options.empty()
                                                 ? 0.0
                                                 : config_.turn_rate_options.front()};
  publishStep(config_.steps == 0);
  for (int k = 0; k < config_.steps && !runtime::stopRequested(); ++k) {
    lifecycle_.waitFor([&] { return ticker.lockstep() && (commands_.contains(k) || !agentLive()); },
                       ticker.tick(k));
    if (runtime::stopRequested()) break;
    previous = controlOf(k, previous);
    simulator_.advance(previous);
    publishStep(k + 1 == config_.steps);
    log()->debug("simulator: step {} published", k + 1);
    report_.step_wall_seconds.push_back(ticker.stepDone());
    report_.steps_done = k + 1;
    lifecycle_.step(k + 1);
  }
  lifecycle_.end(report_, report_.steps_done == config_.steps,
                 {.completed_flush = std::chrono::milliseconds(2000),
                  .linger_for = {{runtime::Role::kAgent, config_.robot}},
                  .linger_seconds = options_.finish_timeout_seconds});
  return report_;
}

}  // namespace igmpc::runtime
