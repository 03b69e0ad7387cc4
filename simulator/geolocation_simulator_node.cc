// SPDX-License-Identifier: Apache-2.0
#include "simulator/geolocation_simulator_node.h"

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>

#include "igmpc/core/error.h"
#include "igmpc/logging.h"
#include "igmpc/report/text_file.h"
#include "igmpc/runtime/heartbeat_sender.h"
#include "igmpc/runtime/mission_ids.h"
#include "igmpc/runtime/peak_memory.h"
#include "igmpc/runtime/startup_rejoin.h"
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
  if (!(command_timeout_seconds > 0.0)) return "command_timeout_seconds: must be > 0";
  if (std::string error =
          runtime::checkLivenessTimings(heartbeat_period_seconds, liveliness_timeout_seconds);
      !error.empty()) {
    return error;
  }
  if (!(finish_timeout_seconds >= 0.0)) return "finish_timeout_seconds: must be >= 0";
  return {};
}

GeolocationSimulatorNode::GeolocationSimulatorNode(const GeolocationMissionConfig& config,
                                                   runtime::Transport& transport,
                                                   SimulatorNodeOptions options)
    : config_(config),
      options_(options),
      simulator_(geolocationSimulator(config)),
      endpoint_(transport, runtime::missionIds(config)),
      peers_(options.liveliness_timeout_seconds) {
  if (const std::string error = options_.validate(); !error.empty()) {
    throw InvalidArgument("SimulatorNodeOptions: " + error);
  }
}

bool GeolocationSimulatorNode::agentLive(RobotId robot) const {
  return peers_.live(runtime::Role::kAgent, robot, Clock::now(),
                     options_.liveliness_timeout_seconds);
}

void GeolocationSimulatorNode::handle(const runtime::Sample& sample, int current_step) {
  if (const auto* heartbeat = std::get_if<runtime::HeartbeatSample>(&sample)) {
    runtime::reportRival(peers_.record(*heartbeat, Clock::now()), *heartbeat, "simulator");
  } else if (const auto* command = std::get_if<runtime::CommandSample>(&sample)) {
    if (command->step < current_step) {
      ++report_.late_commands;
      log()->warn("command of robot {} for step {} arrived after that step was simulated",
                  command->robot.value, command->step);
      return;
    }
    commands_[command->step][command->robot.value] = *command;
  }
}

void GeolocationSimulatorNode::pollOnce(Clock::time_point until, int current_step) {
  if (auto sample = endpoint_.next(std::min(until, Clock::now() + runtime::kPollPeriod))) {
    handle(*sample, current_step);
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

SimulatorReport GeolocationSimulatorNode::run() {
  endpoint_.subscribe(runtime::Topic::kCommand);
  endpoint_.subscribe(runtime::Topic::kHeartbeat);
  endpoint_.advertise(runtime::Topic::kStepClock);
  endpoint_.advertise(runtime::Topic::kUavPose);
  endpoint_.advertise(runtime::Topic::kCameraObservations);
  runtime::HeartbeatSender heartbeat(
      endpoint_.transport(),
      {runtime::Role::kSimulator, RobotId(-1), 0, runtime::NodeState::kStarting, config_.name},
      options_.heartbeat_period_seconds);

  // Wait for the peers, so the lockstep run does not start without them: each must be seen and,
  // with a coordinator, say it hears the peers it needs (the coordinator every agent, each agent
  // the coordinator), since discovery is per pair and under loss one pair can take seconds more.
  const Clock::time_point startup_deadline =
      Clock::now() + durationOf(options_.startup_timeout_seconds);
  auto ready = [&](runtime::Role role, RobotId robot) {
    return peers_.seen(role, robot) &&
           (!options_.expect_coordinator || peers_.connected(role, robot));
  };
  // Every agent and (if expected) the coordinator passes `test`.
  auto everyone = [&](const auto& test) {
    for (const GeolocationUavConfig& uav : config_.uavs) {
      if (!test(runtime::Role::kAgent, uav.id)) return false;
    }
    return !options_.expect_coordinator || test(runtime::Role::kCoordinator, RobotId(-1));
  };
  auto everyoneSeen = [&] { return everyone(ready); };
  auto everyoneHeard = [&] {
    return everyone([&](runtime::Role role, RobotId robot) { return peers_.seen(role, robot); });
  };
  runtime::StartupRejoin rejoin(endpoint_.transport(), options_.rejoin_after_seconds);
  const Clock::time_point earliest_start = Clock::now() + durationOf(options_.start_delay_seconds);
  while (!runtime::stopRequested() && (!everyoneSeen() || Clock::now() < earliest_start) &&
         Clock::now() < std::max(startup_deadline, earliest_start)) {
    pollOnce(std::min(everyoneSeen() ? earliest_start : startup_deadline,
                      Clock::now() + std::chrono::seconds(1)),
             0);
    rejoin.check(everyoneHeard(), "simulator");
  }
  for (const GeolocationUavConfig& uav : config_.uavs) {
    if (!peers_.seen(runtime::Role::kAgent, uav.id)) {
      log()->warn("simulator: agent {} did not appear; its UAV holds its roll", uav.id.value);
    } else if (!ready(runtime::Role::kAgent, uav.id)) {
      log()->warn("simulator: agent {} does not hear the coordinator yet; starting anyway",
                  uav.id.value);
    }
  }
  if (options_.expect_coordinator && !peers_.seen(runtime::Role::kCoordinator)) {
    log()->warn("simulator: the coordinator did not appear; agents fly on their fallback");
  } else if (options_.expect_coordinator && !ready(runtime::Role::kCoordinator, RobotId(-1))) {
    log()->warn("simulator: the coordinator does not hear every agent yet; starting anyway");
  }

  log()->info("simulator: {} in {} mode, {} UAVs, {} targets, {} steps", config_.name,
              runtime::stepModeName(options_.mode), config_.uavs.size(), config_.targets.size(),
              config_.steps);
  // A mission under way (its peers are past step 0): this simulator was restarted. It goes on
  // from its journal, or refuses: starting the world again at step 0 would mix two worlds.
  const int peer_step = peers_.furthestRunningStep(runtime::Role::kSimulator);
  int first_step = 0;
  std::vector<CameraObservation> observations;
  if (!options_.journal_path.empty()) {
    journal_.emplace(options_.journal_path, "simulator", options_.mission_tag, peer_step > 0);
    if (peer_step > 0) first_step = replayJournal(&observations);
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
  heartbeat.update(first_step, runtime::NodeState::kRunning);
  const Clock::time_point start = Clock::now();
  auto step_start = start;
  publishStep(observations, first_step == config_.steps);
  report_.steps_done = first_step;
  for (int k = first_step; k < config_.steps && !runtime::stopRequested(); ++k) {
    const Clock::time_point tick =
        options_.mode == runtime::StepMode::kLockstep
            ? Clock::now() + durationOf(options_.command_timeout_seconds)
            : start + durationOf((k + 1 - first_step) * config_.step_seconds);
    while (!runtime::stopRequested() && Clock::now() < tick) {
      if (options_.mode == runtime::StepMode::kLockstep && commandsComplete(k)) break;
      pollOnce(tick, k);
    }
    if (runtime::stopRequested()) break;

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
        log()->warn("simulator: no command of robot {} for step {}; holding roll {:.4f}", id.value,
                    k, rolls.back());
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

    simulator_.advance(rolls);
    observations = simulator_.observe();
    publishStep(observations, k + 1 == config_.steps);
    const Clock::time_point now = Clock::now();
    report_.step_wall_seconds.push_back(std::chrono::duration<double>(now - step_start).count());
    step_start = now;
    report_.steps_done = k + 1;
    heartbeat.update(k + 1, runtime::NodeState::kRunning);
    log()->debug("simulator: step {} published", k + 1);
  }
  report_.completed = report_.steps_done == config_.steps;
  report_.stopped = runtime::stopRequested();
  heartbeat.update(report_.steps_done, report_.completed ? runtime::NodeState::kFinished
                                                         : runtime::NodeState::kStopping);

  // Keep the transient-local samples available until every peer is done with them.
  if (report_.completed) {
    const Clock::time_point finish_deadline =
        Clock::now() + durationOf(options_.finish_timeout_seconds);
    auto peersDone = [&] {
      const Clock::time_point now = Clock::now();
      if (peers_.live(runtime::Role::kCoordinator, RobotId(-1), now,
                      options_.liveliness_timeout_seconds)) {
        return false;
      }
      for (const GeolocationUavConfig& uav : config_.uavs) {
        if (agentLive(uav.id)) return false;
      }
      return true;
    };
    while (!runtime::stopRequested() && !peersDone() && Clock::now() < finish_deadline) {
      pollOnce(finish_deadline, config_.steps);
    }
  }
  report_.finish(endpoint_, peers_, std::chrono::milliseconds(2000));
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
