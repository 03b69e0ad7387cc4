// SPDX-License-Identifier: Apache-2.0
#include "simulator/geolocation_simulator_node.h"

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>

#include "igmpc/core/error.h"
#include "igmpc/logging.h"
#include "igmpc/report/text_file.h"
#include "igmpc/runtime/coordinator_choice.h"
#include "igmpc/runtime/mission_ids.h"
#include "igmpc/runtime/step_ticker.h"
#include "igmpc/runtime/stop_signal.h"

namespace igmpc::runtime {
namespace {

std::vector<double> poseNumbers(const UavPose& pose) {
  return {pose.x, pose.y, pose.altitude, pose.heading, pose.roll};
}

}  // namespace

std::string SimulatorNodeOptions::validate() const {
  if (!(startup_timeout_seconds >= 0.0)) return "startup_timeout_seconds: must be >= 0";
  if (!(start_delay_seconds >= 0.0)) return "start_delay_seconds: must be >= 0";
  if (!(min_step_seconds >= 0.0)) return "min_step_seconds: must be >= 0";
  if (!(command_timeout_seconds > 0.0)) return "command_timeout_seconds: must be > 0";
  if (std::string error =
          runtime::checkLivenessTimings(heartbeat_period_seconds, liveliness_timeout_seconds);
      !error.empty()) {
    return error;
  }
  if (!(finish_timeout_seconds >= 0.0)) return "finish_timeout_seconds: must be >= 0";
  return {};
}

runtime::NodeLifecycleOptions SimulatorNodeOptions::lifecycle(const std::string& scenario) const {
  return {.identity = {runtime::Role::kSimulator},
          .name = "simulator",
          .scenario = scenario,
          .first_state = runtime::NodeState::kStarting,
          .heartbeat_period_seconds = heartbeat_period_seconds,
          .liveliness_timeout_seconds = liveliness_timeout_seconds,
          .waits = {.end_when_simulator_gone = false}};
}

GeolocationSimulatorNode::GeolocationSimulatorNode(const GeolocationMissionConfig& config,
                                                   runtime::Transport& transport,
                                                   SimulatorNodeOptions options)
    : config_(config),
      options_(options),
      simulator_(geolocationSimulator(config)),
      endpoint_(transport, runtime::missionIds(config)),
      peers_(options.liveliness_timeout_seconds),
      lifecycle_(endpoint_, peers_, options.lifecycle(config.name),
                 [this](const runtime::Sample& sample) { handle(sample); }) {
  if (const std::string error = options_.validate(); !error.empty()) {
    throw InvalidArgument("SimulatorNodeOptions: " + error);
  }
}

bool GeolocationSimulatorNode::agentLive(RobotId robot) const {
  return lifecycle_.live({runtime::Role::kAgent, robot});
}

void GeolocationSimulatorNode::handle(const runtime::Sample& sample) {
  if (const auto* command = std::get_if<runtime::CommandSample>(&sample)) {
    if (command->step < simulator_.step()) {
      ++report_.late_commands;
      log()->warn("command of robot {} for step {} arrived after that step was simulated",
                  command->robot.value, command->step);
      return;
    }
    commands_[command->step][command->robot.value] = *command;
  }
}

bool GeolocationSimulatorNode::commandsComplete(int step) const {
  const auto step_commands = commands_.find(step);
  for (const GeolocationUavConfig& uav : config_.uavs) {
    const bool arrived =
        step_commands != commands_.end() && step_commands->second.contains(uav.id.value);
    if (!arrived && agentLive(uav.id)) return false;
  }
  return true;
}

void GeolocationSimulatorNode::publishStep(const std::vector<CameraObservation>& observations,
                                           bool finished) {
  const int step = simulator_.step();
  for (std::size_t i = 0; i < config_.uavs.size(); ++i) {
    endpoint_.publish(runtime::UavPoseSample{config_.uavs[i].id, step, simulator_.poses()[i]});
  }
  if (step > 0) {  // As in runGeolocationMission, nothing is observed at step 0.
    for (const GeolocationUavConfig& uav : config_.uavs) {
      runtime::CameraObservationsSample own{uav.id, step, {}};
      for (const CameraObservation& observation : observations) {
        if (observation.robot == uav.id) own.observations.push_back(observation);
      }
      endpoint_.publish(own);
    }
  }
  endpoint_.publish(runtime::StepClockSample{step, config_.steps, finished,
                                             options_.mode == runtime::StepMode::kRealTime});
  std::vector<std::vector<double>> poses;
  for (const UavPose& pose : simulator_.poses()) poses.push_back(poseNumbers(pose));
  report_.poses.push_back(poses);
}

int GeolocationSimulatorNode::replayJournal(std::vector<CameraObservation>* observations) {
  // The world is a function of the seed and the rolls applied: flying the journaled rolls again
  // from step 0 gives the same poses, the same draws and so the same observations.
  const std::map<int, std::string>& steps = journal_->steps();
  std::vector<std::vector<double>> poses;
  for (const UavPose& pose : simulator_.poses()) poses.push_back(poseNumbers(pose));
  report_.poses.push_back(poses);
  int step = 0;
  for (auto entry = steps.begin(); entry != steps.end() && entry->first == step; ++entry) {
    const nlohmann::json line = nlohmann::json::parse(entry->second);
    const std::vector<double> rolls = line.at("rolls").get<std::vector<double>>();
    if (rolls.size() != config_.uavs.size()) {
      throw std::runtime_error(journal_->path() + ": step " + std::to_string(step) + " has " +
                               std::to_string(rolls.size()) + " rolls, expected " +
                               std::to_string(config_.uavs.size()));
    }
    simulator_.advance(rolls);
    *observations = simulator_.observe();
    report_.missing_commands = line.at("missing_commands").get<int>();
    report_.fallback_commands = line.at("fallback_commands").get<int>();
    report_.late_commands = line.at("late_commands").get<int>();
    report_.late_steps = line.at("late_steps").get<int>();
    ++step;
    poses.clear();
    for (const UavPose& pose : simulator_.poses()) poses.push_back(poseNumbers(pose));
    report_.poses.push_back(poses);
  }
  // publishStep records the poses of the step it publishes: the last replayed one.
  report_.poses.pop_back();
  if (step < static_cast<int>(steps.size())) {
    log()->warn("simulator: its journal has a gap after step {}: replayed that far", step);
  }
  return step;
}

void GeolocationSimulatorNode::awaitPeers() {
  // Wait for the peers, so the lockstep run does not start without them: each must be seen and,
  // with a coordinator, say it hears the peers it needs (the coordinator every agent, each agent
  // the coordinator), since discovery is per pair and under loss one pair can take seconds more.
  std::vector<runtime::PeerId> needed;
  for (const GeolocationUavConfig& uav : config_.uavs) {
    needed.push_back({runtime::Role::kAgent, uav.id});
  }
  if (options_.expect_coordinator) needed.push_back({runtime::Role::kCoordinator});
  if (options_.expect_standby) needed.push_back({runtime::Role::kStandbyCoordinator});
  // A viewer says it is connected once it hears every process and matched every writer it reads.
  if (options_.wait_for_viewer) needed.push_back({runtime::Role::kViewer});
  runtime::StartupHandshake handshake(
      lifecycle_, peers_,
      {.needed = needed,
       .needs_connected =
           options_.expect_coordinator || options_.expect_standby || options_.wait_for_viewer,
       .rejoin_after_seconds = options_.rejoin_after_seconds});
  handshake.awaitEveryone(durationOf(options_.start_delay_seconds),
                          durationOf(options_.startup_timeout_seconds));
  for (const GeolocationUavConfig& uav : config_.uavs) {
    if (!peers_.seen(runtime::Role::kAgent, uav.id)) {
      log()->warn("simulator: agent {} did not appear; its UAV holds its roll", uav.id.value);
    } else if (!handshake.ready({runtime::Role::kAgent, uav.id})) {
      log()->warn("simulator: agent {} does not hear the coordinator yet; starting anyway",
                  uav.id.value);
    }
  }
  if (options_.expect_standby && !handshake.ready({runtime::Role::kStandbyCoordinator})) {
    log()->warn("simulator: the standby coordinator {}; starting anyway",
                peers_.seen(runtime::Role::kStandbyCoordinator) ? "does not hear every agent yet"
                                                                : "did not appear");
  }
  if (options_.wait_for_viewer && !handshake.ready({runtime::Role::kViewer})) {
    log()->warn("simulator: {}; starting anyway",
                peers_.seen(runtime::Role::kViewer)
                    ? "the viewer does not hear the whole mission yet"
                    : "no viewer appeared (igmpc-viewer --announce)");
  }
  if (options_.expect_coordinator && !peers_.seen(runtime::Role::kCoordinator)) {
    log()->warn("simulator: the coordinator did not appear; agents fly on their fallback");
  } else if (options_.expect_coordinator && !handshake.ready({runtime::Role::kCoordinator})) {
    log()->warn("simulator: the coordinator does not hear every agent yet; starting anyway");
  }
}

int GeolocationSimulatorNode::resume(std::vector<CameraObservation>* observations) {
  // A mission under way (its peers are past step 0): this simulator was restarted. It goes on
  // from its journal, or refuses: starting the world again at step 0 would mix two worlds.
  const int peer_step = peers_.furthestRunningStep(runtime::Role::kSimulator);
  int first_step = 0;
  if (!options_.journal_path.empty()) {
    journal_.emplace(options_.journal_path, "simulator", options_.mission_tag, peer_step > 0);
    if (peer_step > 0) first_step = replayJournal(observations);
  }
  if (peer_step > 0 && first_step == 0) {
    throw InvalidArgument(
        "the mission is already at step " + std::to_string(peer_step) +
        " (its agents and coordinator say so) and this simulator has no journal of it to go on "
        "from" +
        (options_.journal_path.empty() ? std::string(" (no --out)")
                                       : " (" + options_.journal_path + ")") +
        ": starting the world again at step 0 would mix two worlds. Restart it with the --out "
        "of the simulator that stopped, or start a new mission");
  }
  if (first_step > 0) {
    log()->warn(
        "simulator: restarted into a mission under way: replayed steps 0-{} from its "
        "journal, going on from step {}",
        first_step - 1, first_step);
  }
  return first_step;
}

std::vector<double> GeolocationSimulatorNode::rollsOf(int k) {
  std::vector<double> rolls;
  bool late = false;
  for (std::size_t i = 0; i < config_.uavs.size(); ++i) {
    const RobotId id = config_.uavs[i].id;
    const auto step_commands = commands_.find(k);
    if (step_commands != commands_.end() && step_commands->second.contains(id.value)) {
      const runtime::CommandSample& command = step_commands->second.at(id.value);
      rolls.push_back(command.roll);
      report_.fallback_commands += command.fallback ? 1 : 0;
    } else {
      rolls.push_back(simulator_.poses()[i].roll);
      ++report_.missing_commands;
      late = late || agentLive(id);
      log()->warn("simulator: no command of robot {} for step {}; holding roll {:.4f}", id.value, k,
                  rolls.back());
    }
  }
  report_.late_steps += late && options_.mode == runtime::StepMode::kRealTime ? 1 : 0;
  commands_.erase(k);
  if (journal_) {
    journal_->append(k, nlohmann::json{{"rolls", rolls},
                                       {"missing_commands", report_.missing_commands},
                                       {"fallback_commands", report_.fallback_commands},
                                       {"late_commands", report_.late_commands},
                                       {"late_steps", report_.late_steps}}
                            .dump());
  }
  return rolls;
}

SimulatorReport GeolocationSimulatorNode::run() {
  lifecycle_.start(
      {runtime::Topic::kCommand},
      {runtime::Topic::kStepClock, runtime::Topic::kUavPose, runtime::Topic::kCameraObservations});
  awaitPeers();
  log()->info("simulator: {} in {} mode, {} UAVs, {} targets, {} steps", config_.name,
              runtime::stepModeName(options_.mode), config_.uavs.size(), config_.targets.size(),
              config_.steps);
  std::vector<CameraObservation> observations;
  const int first_step = resume(&observations);
  lifecycle_.step(first_step);
  runtime::StepTicker ticker(options_.mode, config_.step_seconds, first_step,
                             options_.command_timeout_seconds);
  publishStep(observations, first_step == config_.steps);
  report_.steps_done = first_step;
  for (int k = first_step; k < config_.steps && !runtime::stopRequested(); ++k) {
    // An expected standby coordinator joins at step 0 (its heartbeat says so) before step 1, or
    // a starved one would join at step 1 and its record would lack the plan of step 0.
    const auto standbyJoined = [&] {
      return k > 0 || !options_.expect_standby ||
             !lifecycle_.live({runtime::Role::kStandbyCoordinator}) ||
             runtime::joinedAtStep(peers_, runtime::Role::kStandbyCoordinator).has_value();
    };
    const Clock::time_point step_start = Clock::now();
    lifecycle_.waitFor([&] { return ticker.lockstep() && commandsComplete(k) && standbyJoined(); },
                       ticker.tick(k));
    if (options_.min_step_seconds > 0.0) {  // heartbeats are still handled meanwhile
      lifecycle_.waitFor([] { return false; }, step_start + durationOf(options_.min_step_seconds));
    }
    if (runtime::stopRequested()) break;
    simulator_.advance(rollsOf(k));
    observations = simulator_.observe();
    publishStep(observations, k + 1 == config_.steps);
    report_.step_wall_seconds.push_back(ticker.stepDone());
    report_.steps_done = k + 1;
    lifecycle_.step(k + 1);
    log()->debug("simulator: step {} published", k + 1);
  }
  // Keep the transient-local samples available until every peer is done with them.
  std::vector<runtime::PeerId> peers{{runtime::Role::kCoordinator},
                                     {runtime::Role::kStandbyCoordinator}};
  for (const GeolocationUavConfig& uav : config_.uavs) {
    peers.push_back({runtime::Role::kAgent, uav.id});
  }
  lifecycle_.end(report_, report_.steps_done == config_.steps,
                 {.completed_flush = std::chrono::milliseconds(2000),
                  .linger_for = peers,
                  .linger_seconds = options_.finish_timeout_seconds});
  log()->info("simulator: {} of {} steps, {} missing commands, {} fallback commands",
              report_.steps_done, config_.steps, report_.missing_commands,
              report_.fallback_commands);
  return report_;
}

void writeSimulatorReport(const SimulatorReport& report, const std::string& path) {
  nlohmann::json json = nodeReportJson(report);
  json["missing_commands"] = report.missing_commands;
  json["late_commands"] = report.late_commands;
  json["fallback_commands"] = report.fallback_commands;
  json["late_steps"] = report.late_steps;
  json["step_wall_seconds"] = report.step_wall_seconds;
  json["poses"] = report.poses;
  writeReportJson(path, json);
}

}  // namespace igmpc::runtime
