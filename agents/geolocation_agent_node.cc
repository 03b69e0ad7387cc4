// SPDX-License-Identifier: Apache-2.0
#include "agents/geolocation_agent_node.h"

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>

#include "igmpc/core/error.h"
#include "igmpc/logging.h"
#include "igmpc/mission/geolocation_step.h"
#include "igmpc/report/text_file.h"
#include "igmpc/runtime/contribution_ledger.h"
#include "igmpc/runtime/coordinator_choice.h"
#include "igmpc/runtime/mission_ids.h"
#include "igmpc/runtime/stop_signal.h"

namespace igmpc::runtime {
namespace {

std::size_t uavIndex(const GeolocationMissionConfig& config, RobotId robot) {
  for (std::size_t i = 0; i < config.uavs.size(); ++i) {
    if (config.uavs[i].id == robot) return i;
  }
  throw InvalidArgument("agent: robot " + std::to_string(robot.value) +
                        " is not a UAV of scenario " + config.name);
}

// The agent's own planner: this UAV alone, greedy, no refinement.
GeolocationPlannerConfig fallbackPlannerConfig(const GeolocationMissionConfig& config,
                                               std::size_t index) {
  const GeolocationPlannerConfig all = geolocationPlannerConfig(config);
  GeolocationPlannerConfig own = all;
  own.uavs = {all.uavs[index]};
  own.fixed_rolls = {all.fixed_rolls[index]};
  own.settings.strategy = Strategy::kGreedy;
  own.settings.refine = false;
  return own;
}

}  // namespace

std::string AgentNodeOptions::validate() const {
  if (robot.value < 0) return "robot: must be >= 0";
  if (!(plan_timeout_seconds > 0.0)) return "plan_timeout_seconds: must be > 0";
  if (!(absent_coordinator_seconds >= 0.0)) return "absent_coordinator_seconds: must be >= 0";
  if (!(startup_grace_seconds >= 0.0)) return "startup_grace_seconds: must be >= 0";
  if (!(real_time_plan_fraction > 0.0 && real_time_plan_fraction < 1.0)) {
    return "real_time_plan_fraction: must be in (0, 1)";
  }
  if (!(simulator_timeout_seconds > 0.0)) return "simulator_timeout_seconds: must be > 0";
  if (std::string error =
          runtime::checkLivenessTimings(heartbeat_period_seconds, liveliness_timeout_seconds);
      !error.empty()) {
    return error;
  }
  return {};
}

runtime::NodeLifecycleOptions AgentNodeOptions::lifecycle(const std::string& scenario,
                                                          runtime::WaitRules waits) const {
  return {.identity = {runtime::Role::kAgent, robot},
          .name = "agent " + std::to_string(robot.value),
          .scenario = scenario,
          .heartbeat_period_seconds = heartbeat_period_seconds,
          .liveliness_timeout_seconds = liveliness_timeout_seconds,
          .simulator_timeout_seconds = simulator_timeout_seconds,
          .waits = std::move(waits)};
}

GeolocationAgentNode::GeolocationAgentNode(const GeolocationMissionConfig& config,
                                           runtime::Transport& transport, AgentNodeOptions options)
    : config_(config),
      options_(options),
      index_(uavIndex(config, options.robot)),
      planner_config_(fallbackPlannerConfig(config, index_)),
      fallback_planner_(planner_config_),
      random_(MissionSeeds::from(config.seed).planner ^
              (0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(options.robot.value + 1))),
      endpoint_(transport, runtime::missionIds(config)),
      peers_(options.liveliness_timeout_seconds),
      // Its waits go on when the simulator is gone: run() checks that between them.
      lifecycle_(endpoint_, peers_,
                 options.lifecycle(config.name, {.end_when_simulator_gone = false}),
                 [this](const runtime::Sample& sample) { handle(sample); }),
      local_belief_(initialGeolocationBelief(config)) {
  if (const std::string error = options_.validate(); !error.empty()) {
    throw InvalidArgument("AgentNodeOptions: " + error);
  }
  report_.robot = options_.robot;
}

bool GeolocationAgentNode::coordinatorLive() const {
  return lifecycle_.live({runtime::Role::kCoordinator}) ||
         lifecycle_.live({runtime::Role::kStandbyCoordinator});
}

std::optional<runtime::PlanSample> GeolocationAgentNode::followedPlan(int k) const {
  const auto of = [&](runtime::CoordinatorSlot slot) -> std::optional<runtime::PlanSample> {
    const std::map<int, runtime::PlanSample>& plans = plans_[static_cast<int>(slot)];
    const auto found = plans.find(k);
    if (found == plans.end()) return std::nullopt;
    return found->second;
  };
  if (const std::optional<runtime::CoordinatorSlot> followed =
          runtime::followedCoordinator(peers_, Clock::now(), options_.liveliness_timeout_seconds)) {
    return of(*followed);
  }
  if (std::optional<runtime::PlanSample> primary = of(runtime::CoordinatorSlot::kPrimary)) {
    return primary;
  }
  return of(runtime::CoordinatorSlot::kStandby);
}

void GeolocationAgentNode::handle(const runtime::Sample& sample) {
  const RobotId own = options_.robot;
  if (const auto* clock = std::get_if<runtime::StepClockSample>(&sample)) {
    clock_step_ = std::max(clock_step_, clock->step);
  } else if (const auto* pose = std::get_if<runtime::UavPoseSample>(&sample)) {
    if (pose->robot != own) return;
    poses_[pose->step] = pose->pose;
    pose_arrivals_.try_emplace(pose->step, Clock::now());
  } else if (const auto* camera = std::get_if<runtime::CameraObservationsSample>(&sample)) {
    if (camera->robot == own) observations_[camera->step] = camera->observations;
  } else if (const auto* fused = std::get_if<runtime::FusedEstimateSample>(&sample)) {
    fused_[fused->step] = fused->belief;
  } else if (const auto* plan = std::get_if<runtime::PlanSample>(&sample)) {
    if (plan->robot != own) return;
    if (plan->step < finished_plans_before_) {
      // The other coordinator's plan of a step flown on a plan is no news.
      if (fell_back_at_.erase(plan->step) > 0) {
        ++report_.late_plans;
        log()->warn("agent {}: the plan for step {} arrived after the agent fell back", own.value,
                    plan->step);
      }
      return;
    }
    const runtime::CoordinatorSlot slot =
        plan->standby ? runtime::CoordinatorSlot::kStandby : runtime::CoordinatorSlot::kPrimary;
    plans_[static_cast<int>(slot)][plan->step] = *plan;
    latest_plan_step_ = std::max(latest_plan_step_, plan->step);
  }
}

Clock::time_point GeolocationAgentNode::planDeadline(Clock::time_point pose_arrival) const {
  if (options_.mode == runtime::StepMode::kRealTime) {
    return pose_arrival + durationOf(options_.real_time_plan_fraction * config_.step_seconds);
  }
  if (coordinatorLive()) return pose_arrival + durationOf(options_.plan_timeout_seconds);
  return std::max(pose_arrival + durationOf(options_.absent_coordinator_seconds),
                  joined_ + durationOf(options_.startup_grace_seconds));
}

void GeolocationAgentNode::publishContributions(int step) {
  AgentStepRecord& record = report_.steps.back();
  // Linearise at the coordinator's estimate of the step before, as runGeolocationMission does;
  // without it (coordinator absent or late) at the agent's own belief.
  const Clock::time_point arrival = pose_arrivals_.at(step);
  // Not long when the estimate is late for a reason. Just joined or rejoined: the coordinator may
  // be steps behind, waiting for this very report (it stops waiting for the steps this agent
  // skipped once a later report arrives). A plan made after that estimate already came: the
  // estimate is on its way, or was lost while this process was hung (a reader keeps only the
  // last few), so give it a liveliness timeout, not the plan timeout.
  Clock::time_point until = planDeadline(arrival);
  if (options_.mode == runtime::StepMode::kRealTime) {
    until = arrival + durationOf(0.3 * config_.step_seconds);
  } else if (catching_up_) {
    until = arrival + durationOf(options_.absent_coordinator_seconds);
  } else if (latest_plan_step_ >= step - 1) {
    until = std::min(until, arrival + durationOf(options_.liveliness_timeout_seconds));
  }
  const bool have_estimate = lifecycle_.waitFor([&] { return fused_.contains(step - 1); }, until);
  catching_up_ = false;
  if (have_estimate) {
    local_belief_ = fused_.at(step - 1);
  } else if (!runtime::stopRequested()) {
    record.fused_estimate = false;
    log()->warn("agent {}: no fused estimate of step {}; contributions linearised at own belief",
                options_.robot.value, step - 1);
  }
  publishObservationsOf(step, &record);
}

void GeolocationAgentNode::publishObservationsOf(int step, AgentStepRecord* record) {
  const BearingElevationCamera& camera = planner_config_.uavs.front().camera;
  const UavPose& pose = poses_.at(step);
  const RobotStepOutput output =
      robotStepOutput(camera, pose, local_belief_, observations_.at(step));
  const std::int64_t first = runtime::firstSequenceNumber(step);
  std::int64_t next = first;
  for (const InformationContribution& contribution : output.contributions) {
    endpoint_.publish(runtime::ContributionSample{next++, contribution});
  }
  for (const CameraObservation& detection : output.detections) {
    endpoint_.publish(runtime::DetectionSample{next++, detection, pose});
  }
  endpoint_.publish(runtime::StepReportSample{options_.robot, step, first, next});
  log()->debug("agent {}: step {}: published {} contributions and {} detections",
               options_.robot.value, step, output.contributions.size(), output.detections.size());
  record->contributions = static_cast<int>(output.contributions.size());
  record->detections = static_cast<int>(output.detections.size());
  // The agent's own view of the step, for its fallback: what it knew plus what it saw.
  const std::map<RobotId, RobotView> views{{options_.robot, {&camera, pose}}};
  local_belief_ = fuseStep(local_belief_, output.contributions, output.detections, views,
                           config_.initialisation);
}

double GeolocationAgentNode::fallbackRoll(int step, AgentStepRecord* record) {
  const auto fused = fused_.find(step);
  const GeolocationBelief& belief = fused != fused_.end() ? fused->second : local_belief_;
  const std::vector<UavPose> poses{poses_.at(step)};
  const Objective objective =
      objectiveAt(config_.objective_schedule, MatrixKind::kInformation, step);
  const Deadline deadline =
      options_.mode == runtime::StepMode::kRealTime
          ? Deadline::in(std::max(
                0.01, (1.0 - options_.real_time_plan_fraction) * config_.step_seconds * 0.5))
          : Deadline::in(config_.planner.deadline_seconds);
  const GeolocationPlanningResult result = fallback_planner_.plan(
      poses, belief, objective, random_, deadline.cancelledBy(runtime::stopFlag()));
  const double roll = fallback_planner_.firstControls(result, poses).front();
  record->feasible = fallback_planner_.feasibleStep(poses, belief, {roll});
  record->fallback = true;
  ++report_.fallback_steps;
  if (!record->feasible) ++report_.infeasible_fallbacks;
  log()->warn("agent {}: no plan for step {} by the deadline; fallback greedy roll {:.4f} rad ({})",
              options_.robot.value, step, roll,
              record->feasible ? "within every constraint" : "no feasible option: closest roll");
  return roll;
}

bool GeolocationAgentNode::haveStepData(int k) const {
  return poses_.contains(k) && (k == 0 || observations_.contains(k));
}

int GeolocationAgentNode::catchUp(int k) {
  // Its UAV held its roll meanwhile, but what its camera saw is still worth sending: the
  // coordinator fuses late contributions (the targets do not move).
  log()->warn(
      "agent {}: {} steps behind the simulator; sending what it saw and rejoining at step {}",
      options_.robot.value, clock_step_ - k, clock_step_);
  ++report_.rejoins;
  report_.skipped_steps += clock_step_ - k;
  lifecycle_.waitFor(
      [&] {
        for (int late = std::max(k, 1); late < clock_step_; ++late) {
          if (!poses_.contains(late) || !observations_.contains(late)) return false;
        }
        return true;
      },
      Clock::now() + std::chrono::seconds(1));
  for (int late = std::max(k, 1); late < clock_step_; ++late) {
    if (!poses_.contains(late) || !observations_.contains(late)) continue;
    report_.steps.push_back({});
    report_.steps.back().step = late;
    report_.steps.back().late = true;
    publishObservationsOf(late, &report_.steps.back());
  }
  catching_up_ = true;
  return clock_step_;
}

void GeolocationAgentNode::join() {
  // Join at the simulator's current step: 0 on a fresh start (it waits for every agent to say it
  // hears the simulator and the coordinator: discovery of one pair can take seconds under packet
  // loss), later after a restart (the clock is durable). Connected only after a claim window: a
  // heartbeat of another live agent for this robot would be heard within it (every process's
  // heartbeats come each period).
  const auto claim_window =
      durationOf(2.0 * options_.heartbeat_period_seconds) + runtime::kPollPeriod;
  runtime::StartupHandshake handshake(
      lifecycle_, peers_,
      {.needed = {{runtime::Role::kSimulator}, {runtime::Role::kCoordinator}},
       .claim_window = claim_window,
       .rejoin_after_seconds = options_.rejoin_after_seconds});
  // A finished simulator still heartbeats until its peers are done; only silence or a stop
  // means it is gone.
  handshake.await([&] { return clock_step_ >= 0; }, Clock::time_point::max(),
                  [&] { return lifecycle_.simulatorGone(); });
  // Nothing is published before the claim window has passed without a rival: two agents for one
  // robot would send two cameras' contributions under one robot's sequence numbers.
  if (const auto& rival = handshake.claim(
          Clock::now() + durationOf(options_.startup_grace_seconds) + claim_window)) {
    throw InvalidArgument("robot " + std::to_string(options_.robot.value) +
                          " is already flown by another live agent (heard at step " +
                          std::to_string(rival->step) +
                          "): refusing to start a second agent for one robot. Stop that one "
                          "first, or give this one the --robot it should fly");
  }
  joined_ = Clock::now();
  report_.joined_at_step = std::max(0, clock_step_);
  catching_up_ = report_.joined_at_step > 0;
  if (report_.joined_at_step > 0) {
    log()->warn("agent {}: joining the mission at step {} (restarted?)", options_.robot.value,
                report_.joined_at_step);
  }
}

bool GeolocationAgentNode::awaitStepData(int* k) {
  // The data of step k, unless the simulator is past it: this process was hung or cut off, and
  // the steps simulated without it are gone (after a rejoin their poses may be, too).
  const auto catchUpIfBehind = [&] {
    lifecycle_.drain();
    if (clock_step_ > *k) *k = catchUp(*k);
  };
  while (lifecycle_.awaitStepData([&] { return haveStepData(*k) || clock_step_ > *k; },
                                  catchUpIfBehind)) {
    if (haveStepData(*k)) return true;
  }
  return false;
}

std::optional<runtime::PlanSample> GeolocationAgentNode::awaitPlan(int k) {
  const Clock::time_point arrival = pose_arrivals_.at(k);
  std::optional<runtime::PlanSample> plan;
  while (!runtime::stopRequested()) {
    // Re-evaluated while waiting: a coordinator may appear, vanish or hang meanwhile.
    const Clock::time_point deadline = planDeadline(arrival);
    if (lifecycle_.waitFor([&] { return (plan = followedPlan(k)).has_value(); },
                           std::min(deadline, Clock::now() + std::chrono::milliseconds(200)))) {
      return plan;
    }
    if (Clock::now() >= planDeadline(arrival)) return std::nullopt;
    // The simulator moved on (this process was hung): the step is gone, and its plan may
    // have been lost meanwhile. The next step rejoins.
    if (clock_step_ > k) return std::nullopt;
  }
  return std::nullopt;
}

void GeolocationAgentNode::command(int k, const std::optional<runtime::PlanSample>& plan,
                                   AgentStepRecord* record) {
  const double roll = plan ? plan->rolls.front() : fallbackRoll(k, record);
  record->roll = roll;
  record->standby_plan = plan && plan->standby;
  report_.standby_plans += record->standby_plan ? 1 : 0;
  if (!plan) fell_back_at_.insert(k);
  endpoint_.publish(runtime::CommandSample{options_.robot, k, roll, !plan});
  // Forget what no later step needs.
  for (std::map<int, runtime::PlanSample>& plans : plans_) {
    plans.erase(plans.begin(), plans.upper_bound(k));
  }
  fell_back_at_.erase(fell_back_at_.begin(), fell_back_at_.lower_bound(k - 64));
  if (fused_.size() > 4) fused_.erase(fused_.begin(), fused_.lower_bound(k - 2));
  // Older poses and observations arrive as history after a restart; no later step needs them.
  poses_.erase(poses_.begin(), poses_.lower_bound(k));
  pose_arrivals_.erase(pose_arrivals_.begin(), pose_arrivals_.lower_bound(k));
  observations_.erase(observations_.begin(), observations_.lower_bound(k));
}

AgentReport GeolocationAgentNode::run() {
  const runtime::SampleFilter own = runtime::onlyRobot(options_.robot);  // linear in the team
  lifecycle_.start({runtime::Topic::kStepClock,
                    {runtime::Topic::kUavPose, own},
                    {runtime::Topic::kCameraObservations, own},
                    runtime::Topic::kFusedEstimate,
                    {runtime::Topic::kPlan, own}},
                   {runtime::Topic::kContribution, runtime::Topic::kDetection,
                    runtime::Topic::kStepReport, runtime::Topic::kCommand});
  log()->info("agent {}: {} in {} mode", options_.robot.value, config_.name,
              runtime::stepModeName(options_.mode));
  join();
  for (int k = report_.joined_at_step; k <= config_.steps && clock_step_ >= 0; ++k) {
    if (!awaitStepData(&k)) break;
    lifecycle_.step(k);
    report_.steps.push_back({});
    AgentStepRecord& record = report_.steps.back();
    record.step = k;
    if (k > 0) publishContributions(k);
    if (runtime::stopRequested()) break;
    if (k == config_.steps) {
      report_.steps_done = k;
      break;
    }
    // The plan of step k, or the fallback; none if the simulator moved on meanwhile.
    const std::optional<runtime::PlanSample> plan = awaitPlan(k);
    if (runtime::stopRequested()) break;
    finished_plans_before_ = k + 1;
    record.late = !plan && clock_step_ > k;
    if (!record.late) command(k, plan, &record);
    report_.steps_done = k + 1;
  }
  // The coordinator must receive the last contributions before this writer goes away.
  // (A stopped agent does not wait long: its peers are stopping too.)
  lifecycle_.end(report_,
                 report_.steps_done == config_.steps && !report_.steps.empty() &&
                     report_.steps.back().step == config_.steps,
                 {.completed_flush = std::chrono::milliseconds(10000)});
  log()->info("agent {}: {} steps, {} on the fallback", options_.robot.value, report_.steps_done,
              report_.fallback_steps);
  return report_;
}

void writeAgentReport(const AgentReport& report, const std::string& path) {
  nlohmann::json json = nodeReportJson(report);
  json["robot"] = report.robot.value;
  json["fallback_steps"] = report.fallback_steps;
  json["infeasible_fallbacks"] = report.infeasible_fallbacks;
  json["late_plans"] = report.late_plans;
  json["standby_plans"] = report.standby_plans;
  json["joined_at_step"] = report.joined_at_step;
  json["rejoins"] = report.rejoins;
  json["skipped_steps"] = report.skipped_steps;
  nlohmann::json steps = nlohmann::json::array();
  for (const AgentStepRecord& step : report.steps) {
    steps.push_back({{"step", step.step},
                     {"roll", step.roll},
                     {"fallback", step.fallback},
                     {"feasible", step.feasible},
                     {"fused_estimate", step.fused_estimate},
                     {"contributions", step.contributions},
                     {"detections", step.detections},
                     {"late", step.late},
                     {"standby_plan", step.standby_plan}});
  }
  json["steps"] = steps;
  writeReportJson(path, json);
}

}  // namespace igmpc::runtime
