// SPDX-License-Identifier: Apache-2.0
#include "services/coordinator/geolocation_coordinator_node.h"

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>

#include "igmpc/core/error.h"
#include "igmpc/logging.h"
#include "igmpc/mission/geolocation_fusion_centre.h"
#include "igmpc/mission/geolocation_step.h"
#include "igmpc/planning/geolocation_planner.h"
#include "igmpc/report/text_file.h"
#include "igmpc/runtime/mission_ids.h"
#include "igmpc/runtime/stop_signal.h"

namespace igmpc::runtime {
namespace {

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

std::string CoordinatorNodeOptions::validate() const {
  if (!(contribution_timeout_seconds > 0.0)) return "contribution_timeout_seconds: must be > 0";
  if (!(real_time_fusion_fraction > 0.0 && real_time_fusion_fraction < 1.0)) {
    return "real_time_fusion_fraction: must be in (0, 1)";
  }
  if (!(real_time_plan_fraction > 0.0 && real_time_plan_fraction < 1.0)) {
    return "real_time_plan_fraction: must be in (0, 1)";
  }
  if (!(startup_grace_seconds >= 0.0)) return "startup_grace_seconds: must be >= 0";
  if (!(simulator_timeout_seconds > 0.0)) return "simulator_timeout_seconds: must be > 0";
  if (std::string error =
          runtime::checkLivenessTimings(heartbeat_period_seconds, liveliness_timeout_seconds);
      !error.empty()) {
    return error;
  }
  return {};
}

GeolocationCoordinatorNode::GeolocationCoordinatorNode(const GeolocationMissionConfig& config,
                                                       runtime::Transport& transport,
                                                       CoordinatorNodeOptions options,
                                                       GeolocationRefiner* refiner)
    : config_(config),
      options_(options),
      refiner_(refiner),
      endpoint_(transport, runtime::missionIds(config)),
      peers_(options.liveliness_timeout_seconds),
      lifecycle_(endpoint_, peers_,
                 {.identity = {options.standby ? runtime::Role::kStandbyCoordinator
                                               : runtime::Role::kCoordinator},
                  .name = options.standby ? "standby coordinator" : "coordinator",
                  .scenario = config.name,
                  .heartbeat_period_seconds = options.heartbeat_period_seconds,
                  .liveliness_timeout_seconds = options.liveliness_timeout_seconds,
                  .simulator_timeout_seconds = options.simulator_timeout_seconds,
                  // What queued up meanwhile (during a long plan, say) first: judged on
                  // heartbeats not yet handled, a live agent would look silent.
                  .waits = {.drain = true,
                            .after_poll = [this] { notePeerChanges(std::max(0, clock_step_)); }}},
                 [this](const runtime::Sample& sample) { handle(sample); }) {
  if (const std::string error = options_.validate(); !error.empty()) {
    throw InvalidArgument("CoordinatorNodeOptions: " + error);
  }
}

void GeolocationCoordinatorNode::handle(const runtime::Sample& sample) {
  if (const auto* clock = std::get_if<runtime::StepClockSample>(&sample)) {
    if (clock_step_ < 0) joined_ = Clock::now();
    clock_step_ = std::max(clock_step_, clock->step);
  } else if (const auto* pose = std::get_if<runtime::UavPoseSample>(&sample)) {
    poses_[pose->step][pose->robot.value] = pose->pose;
  } else if (const auto* camera = std::get_if<runtime::CameraObservationsSample>(&sample)) {
    observations_[camera->step][camera->robot.value] = camera->observations;
  } else if (const auto* contribution = std::get_if<runtime::ContributionSample>(&sample)) {
    const InformationContribution& value = contribution->contribution;
    if (!ledger_.admit(value.robot, contribution->sequence_number)) {
      duplicates_.record(runtime::Topic::kContribution, runtime::DropReason::kDuplicate);
      log()->debug("coordinator: duplicate contribution {} of robot {} ignored",
                   contribution->sequence_number, value.robot.value);
      return;
    }
    contributions_[pendingStep(value.step)].push_back(value);
  } else if (const auto* detection = std::get_if<runtime::DetectionSample>(&sample)) {
    const CameraObservation& value = detection->observation;
    if (!ledger_.admit(value.robot, detection->sequence_number)) {
      duplicates_.record(runtime::Topic::kDetection, runtime::DropReason::kDuplicate);
      return;
    }
    detections_[pendingStep(value.step)].push_back(*detection);
  } else if (const auto* report = std::get_if<runtime::StepReportSample>(&sample)) {
    ledger_.report(*report);
  }
}

int GeolocationCoordinatorNode::pendingStep(int step) {
  // A step fused already (its robot was late: hung, restarted or cut off) still carries
  // information: the targets do not move, so it is fused with the next step. Replays never get
  // here: the ledger refuses a number it admitted before.
  if (step > report_.steps_done) return step;
  ++report_.late_samples;
  return report_.steps_done + 1;
}

void GeolocationCoordinatorNode::notePeerChanges(int step) {
  const Clock::time_point now = Clock::now();
  for (const GeolocationUavConfig& uav : config_.uavs) {
    const bool absent = agentAbsent(uav.id);
    bool& was_absent = absent_[uav.id.value];
    if (absent == was_absent) continue;
    was_absent = absent;
    const std::optional<Clock::time_point> last = peers_.lastHeard(runtime::Role::kAgent, uav.id);
    PeerEvent event;
    event.robot = uav.id;
    event.step = step;
    event.unix_seconds =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    event.silent_seconds = last ? std::chrono::duration<double>(now - *last).count() : -1.0;
    if (absent) {
      event.kind = peers_.seen(runtime::Role::kAgent, uav.id) ? "lost" : "never_seen";
      ++report_.agent_losses;
      log()->warn(
          "coordinator: robot {} {} at step {} ({:.2f} s without a heartbeat); planning "
          "on without its contributions",
          uav.id.value, event.kind == "lost" ? "lost" : "not seen", step, event.silent_seconds);
    } else {
      event.kind = "rejoined";
      ++report_.agent_rejoins;
      log()->info("coordinator: robot {} back at step {}", uav.id.value, step);
    }
    report_.peer_events.push_back(event);
  }
}

bool GeolocationCoordinatorNode::agentAbsent(RobotId robot) const {
  // A finished agent sent everything before finishing: its samples are still on their way.
  if (!peers_.seen(runtime::Role::kAgent, robot)) {
    return clock_step_ >= 0 && Clock::now() - joined_ > durationOf(options_.startup_grace_seconds);
  }
  return peers_.state(runtime::Role::kAgent, robot) == runtime::NodeState::kStopping ||
         !peers_.heardWithin(runtime::Role::kAgent, robot, Clock::now(),
                             options_.liveliness_timeout_seconds);
}

bool GeolocationCoordinatorNode::stepObserved(int step) const {
  const auto poses = poses_.find(step);
  if (poses == poses_.end() || poses->second.size() != config_.uavs.size()) return false;
  if (step == 0) return true;
  const auto observations = observations_.find(step);
  return observations != observations_.end() && observations->second.size() == config_.uavs.size();
}

bool GeolocationCoordinatorNode::contributionsComplete(int step) const {
  for (const GeolocationUavConfig& uav : config_.uavs) {
    if (ledger_.complete(uav.id, step) || agentAbsent(uav.id)) continue;
    if (!ledger_.hasReport(uav.id, step) && ledger_.reportedAfter(uav.id, step)) continue;
    return false;
  }
  return true;
}

TeamStepOutput GeolocationCoordinatorNode::received(int step,
                                                    const GeolocationPlannerConfig& planner) {
  TeamStepOutput team;
  // A detection carries its UAV's pose: all the fusion needs to initialise its target.
  for (const runtime::DetectionSample& detection : detections_[step]) {
    team.detections.push_back(detection.observation);
    for (std::size_t i = 0; i < config_.uavs.size(); ++i) {
      if (config_.uavs[i].id == detection.observation.robot) {
        team.views[detection.observation.robot] = {&planner.uavs[i].camera, detection.pose};
      }
    }
  }
  team.contributions = std::move(contributions_[step]);
  const std::vector<InformationContribution>& contributions = team.contributions;
  const std::vector<CameraObservation>& detections = team.detections;
  std::int64_t missing = 0;
  for (const GeolocationUavConfig& uav : config_.uavs) {
    if (ledger_.complete(uav.id, step)) continue;
    if (!ledger_.hasReport(uav.id, step)) {
      ++report_.missing_reports;
      log()->warn("coordinator: step {} fused without robot {}'s step report", step, uav.id.value);
      continue;
    }
    const std::vector<std::int64_t> numbers = ledger_.missing(uav.id, step);
    missing += static_cast<std::int64_t>(numbers.size());
    log()->warn("coordinator: step {} fused without {} of robot {}'s contributions", step,
                numbers.size(), uav.id.value);
  }
  ledger_.noteGaps(missing);
  report_.contributions_fused += static_cast<std::int64_t>(contributions.size());
  report_.detections_fused += static_cast<std::int64_t>(detections.size());
  for (const InformationContribution& contribution : contributions) {
    ++report_.fused_by_robot[contribution.robot.value].contributions;
  }
  for (const CameraObservation& detection : detections) {
    ++report_.fused_by_robot[detection.robot.value].detections;
  }
  log()->debug("coordinator: step {} fused ({} contributions, {} detections)", step,
               contributions.size(), detections.size());
  contributions_.erase(step);
  detections_.erase(step);
  return team;
}

std::optional<std::vector<UavPose>> GeolocationCoordinatorNode::receivedPoses(int step) const {
  const auto received = poses_.find(step);
  if (received == poses_.end()) return std::nullopt;
  std::vector<UavPose> poses;
  for (const GeolocationUavConfig& uav : config_.uavs) {
    const auto pose = received->second.find(uav.id.value);
    if (pose == received->second.end()) return std::nullopt;
    poses.push_back(pose->second);
  }
  return poses;
}

std::optional<std::vector<CameraObservation>> GeolocationCoordinatorNode::receivedObservations(
    int step) const {
  const auto received = observations_.find(step);
  if (received == observations_.end()) return std::nullopt;
  std::vector<CameraObservation> observations;
  for (const GeolocationUavConfig& uav : config_.uavs) {
    const auto own = received->second.find(uav.id.value);
    if (own == received->second.end()) return std::nullopt;
    observations.insert(observations.end(), own->second.begin(), own->second.end());
  }
  return observations;
}

void GeolocationCoordinatorNode::advance(GeolocationFusionCentre& centre,
                                         const GeolocationStepRecord& record,
                                         const TeamStepOutput& team) {
  centre.advance(record, team);
  if (journal_ && record.planned) journal_->append(record);
}

void GeolocationCoordinatorNode::rebuild(int step, GeolocationFusionCentre& centre) {
  // Every live agent's history reaches `step` once its report of `step` arrived (reports of one
  // writer arrive in order) and every report it sent is complete.
  const auto start = Clock::now();
  const bool settled = lifecycle_.waitFor(
      [&] {
        for (const GeolocationUavConfig& uav : config_.uavs) {
          const bool caught_up =
              ledger_.hasReport(uav.id, step) && ledger_.completeThrough(uav.id, step);
          if (!caught_up && !agentAbsent(uav.id)) return false;
        }
        return true;
      },
      Clock::now() + durationOf(options_.contribution_timeout_seconds));
  // The record of steps 0..step: what the first life journaled, else what the durable topics
  // hold (the steps no coordinator planned, or a journal lost); a step neither has is missing,
  // its poses repeating the last known ones.
  const std::map<int, GeolocationStepRecord> journaled =
      journal_ ? journal_->steps() : std::map<int, GeolocationStepRecord>{};
  auto posesAt = [&](int k) -> std::optional<std::vector<UavPose>> {
    if (const auto entry = journaled.find(k); entry != journaled.end()) return entry->second.poses;
    if (const auto entry = journaled.find(k - 1); entry != journaled.end()) {
      return entry->second.next_poses;
    }
    return receivedPoses(k);
  };
  const GeolocationPlannerConfig& planner = centre.planner().config();
  std::optional<std::vector<UavPose>> known = posesAt(0);
  std::vector<UavPose> last_known =
      known ? *known : std::vector<UavPose>(config_.uavs.size(), UavPose{});
  if (!known) centre.recorder().recordMissing(0);
  centre.start(last_known);
  int unplanned = 0, missing = known ? 0 : 1;
  for (int k = 0; k < step; ++k) {
    const TeamStepOutput team = received(k + 1, planner);
    if (const auto entry = journaled.find(k); entry != journaled.end()) {
      advance(centre, entry->second, team);
      last_known = entry->second.next_poses;
      continue;
    }
    GeolocationStepRecord recovered;
    recovered.step = k;
    recovered.planned = false;
    recovered.budget_seconds = 0.0;  // not planned here: no deadline
    const std::optional<std::vector<UavPose>> poses = posesAt(k);
    const std::optional<std::vector<UavPose>> next = posesAt(k + 1);
    const std::optional<std::vector<CameraObservation>> observations = receivedObservations(k + 1);
    recovered.poses = poses ? *poses : last_known;
    recovered.next_poses = next ? *next : recovered.poses;
    if (observations) recovered.observations = *observations;
    if (!next || !observations) {
      centre.recorder().recordMissing(k + 1);
      ++missing;
    }
    ++unplanned;
    advance(centre, recovered, team);
    last_known = recovered.next_poses;
  }
  report_.rebuilt_at_step = step;
  report_.steps_done = step;
  report_.rebuild_seconds = secondsSince(start);
  log()->warn(
      "coordinator: started at step {}: rebuilt the fused estimate from {} durable "
      "contributions and {} detections in {:.2f} s{}; the record of steps 0-{}: {} from "
      "the journal, {} not planned centrally, {} missing",
      step, report_.contributions_fused, report_.detections_fused, report_.rebuild_seconds,
      settled ? "" : " (some agents' history incomplete)", step, journaled.size(), unplanned,
      missing);
  if (missing > 0) {
    log()->error(
        "coordinator: {} steps of the record could not be recovered (neither journaled "
        "nor still on the durable topics): run.json lists them as missing_steps",
        missing);
  }
}

void GeolocationCoordinatorNode::publishPlans(int step, const GeolocationPlanningResult& result,
                                              const std::vector<double>& first_controls) {
  for (std::size_t i = 0; i < config_.uavs.size(); ++i) {
    runtime::PlanSample plan{config_.uavs[i].id, step, {}, options_.standby};
    for (const std::vector<double>& joint : result.plan.controls) plan.rolls.push_back(joint[i]);
    if (plan.rolls.empty()) plan.rolls.push_back(first_controls[i]);
    if (plan.rolls.size() > runtime::kMaxPlanSteps) plan.rolls.resize(runtime::kMaxPlanSteps);
    endpoint_.publish(plan);
  }
}

std::optional<int> GeolocationCoordinatorNode::join(GeolocationFusionCentre& centre) {
  // Connected (the simulator waits for it before step 0) once it hears the simulator and every
  // agent.
  std::vector<runtime::PeerId> needed{{runtime::Role::kSimulator}};
  for (const GeolocationUavConfig& uav : config_.uavs) {
    needed.push_back({runtime::Role::kAgent, uav.id});
  }
  runtime::StartupHandshake handshake(lifecycle_, peers_,
                                      {.needed = needed,
                                       .claim_window = Clock::duration::zero(),
                                       .rejoin_after_seconds = options_.rejoin_after_seconds});
  // The simulator's clock says where the mission is: step 0 on a fresh start; later after a
  // restart, when the belief is rebuilt from the agents' durable contributions.
  int first_step = 0;
  bool started = handshake.await([&] { return clock_step_ >= 0; });
  if (started) {
    first_step = clock_step_;
    if (!options_.journal_path.empty()) {
      journal_.emplace(options_.journal_path, options_.mission_tag, first_step > 0);
    }
    started =
        lifecycle_.waitFor([&] { return stepObserved(first_step); }, Clock::time_point::max());
    if (started && first_step > 0) rebuild(first_step, centre);
    poses_.erase(poses_.begin(), poses_.lower_bound(first_step));
    observations_.erase(observations_.begin(), observations_.lower_bound(first_step));
  }
  if (!started) {
    log()->error("coordinator: no poses of step {} (simulator gone or stopped)", first_step);
    return std::nullopt;
  }
  return first_step;
}

bool GeolocationCoordinatorNode::planAndFuse(int k, std::vector<UavPose>* poses,
                                             GeolocationFusionCentre& centre) {
  lifecycle_.step(k);
  const double budget =
      runtime::planningBudgetSeconds(options_.mode, config_.planner.deadline_seconds,
                                     options_.real_time_plan_fraction, config_.step_seconds);
  const GeolocationFusionCentre::PlannedStep planned =
      centre.plan(*poses, budget, runtime::stopFlag());
  publishPlans(k, planned.result, planned.controls);
  const auto plans_published = Clock::now();
  report_.planning_wall_seconds.push_back(planned.seconds);
  if (options_.mode == runtime::StepMode::kRealTime && planned.seconds > budget) {
    ++report_.late_plans;
  }

  // Step k + 1: the simulator's poses and observations, then every agent's contributions.
  const int next = k + 1;
  if (!lifecycle_.waitFor([&] { return stepObserved(next); }, Clock::time_point::max())) {
    return false;
  }
  const Clock::time_point observed = Clock::now();
  const Clock::time_point fusion_deadline =
      options_.mode == runtime::StepMode::kLockstep
          ? observed + durationOf(options_.contribution_timeout_seconds)
          : observed + durationOf(options_.real_time_fusion_fraction * config_.step_seconds);
  const bool complete =
      lifecycle_.waitFor([&] { return contributionsComplete(next); }, fusion_deadline);
  if (runtime::stopRequested()) return false;
  report_.incomplete_fusions += complete ? 0 : 1;

  const std::vector<UavPose> next_poses = *receivedPoses(next);
  const GeolocationStepRecord record{k,          *poses,
                                     next_poses, *receivedObservations(next),
                                     true,       planningSummary(planned.result, planned.seconds),
                                     budget};
  advance(centre, record, received(next, centre.planner().config()));
  endpoint_.publish(runtime::FusedEstimateSample{next, centre.belief(), options_.standby});
  bool off_plan = false;
  for (std::size_t i = 0; i < next_poses.size() && i < planned.controls.size(); ++i) {
    off_plan = off_plan || next_poses[i].roll != planned.controls[i];
  }
  report_.off_plan_steps += off_plan ? 1 : 0;
  // One line per step on the terminal, in both modes (numbers as run.json holds them).
  const MissionRecord& so_far = centre.recorder().record();
  log()->info(
      "coordinator: step {} of {}: {} = {:.6g}, fallback (off-plan) steps {}, late plans {}", next,
      config_.steps, so_far.objective_names.back(), so_far.objective_values.back(),
      report_.off_plan_steps, report_.late_plans);
  report_.loop_wall_seconds.push_back(secondsSince(plans_published));
  report_.steps_done = next;

  // The simulator's samples of a fused step are stale (an agent's late ones are not).
  for (runtime::Topic topic : {runtime::Topic::kCameraObservations, runtime::Topic::kUavPose}) {
    endpoint_.validator().setOldestStep(topic, next + 1);
  }
  poses_.erase(k);
  observations_.erase(next);
  *poses = next_poses;
  return true;
}

CoordinatorReport GeolocationCoordinatorNode::run() {
  lifecycle_.start(
      {runtime::Topic::kStepClock, runtime::Topic::kUavPose, runtime::Topic::kCameraObservations,
       runtime::Topic::kContribution, runtime::Topic::kDetection, runtime::Topic::kStepReport},
      {runtime::Topic::kFusedEstimate, runtime::Topic::kPlan});
  // Contributions exist from step 1 on; anything older is a replay.
  for (runtime::Topic topic : {runtime::Topic::kContribution, runtime::Topic::kDetection,
                               runtime::Topic::kStepReport, runtime::Topic::kCameraObservations}) {
    endpoint_.validator().setOldestStep(topic, 1);
  }
  GeolocationFusionCentre centre(config_, refiner_);
  log()->info("coordinator: {} in {} mode, strategy {}{}{}", config_.name,
              runtime::stepModeName(options_.mode), strategyName(config_.planner.strategy),
              refiner_ != nullptr ? " with refinement" : "",
              options_.standby ? ", as the standby" : "");
  for (const std::string& warning : startInsideZoneWarnings(config_)) {
    log()->warn("coordinator: {}", warning);
  }
  const std::optional<int> first_step = join(centre);
  if (!first_step) {
    lifecycle_.end(report_, false, {});
    return report_;
  }
  std::vector<UavPose> poses = *receivedPoses(*first_step);  // stepObserved: all there
  if (*first_step == 0) centre.start(poses);  // after a restart, rebuild() recorded 0..first_step
  // Agents follow the live coordinator that joined first (followedCoordinator).
  lifecycle_.markJoined(*first_step);
  endpoint_.publish(runtime::FusedEstimateSample{*first_step, centre.belief(), options_.standby});
  for (int k = *first_step; k < config_.steps; ++k) {
    if (!planAndFuse(k, &poses, centre)) break;
  }
  lifecycle_.end(report_, report_.steps_done == config_.steps,
                 {.completed_flush = std::chrono::milliseconds(5000)});
  // Stopped (SIGINT/SIGTERM): the steps fused so far, marked interrupted.
  if (report_.completed || report_.stopped) record_ = centre.finish();
  report_.duplicates = ledger_.duplicates();
  report_.gaps = ledger_.gaps();
  report_.drops.add(duplicates_);
  log()->info(
      "coordinator: {} of {} steps fused, {} invalid samples dropped, {} duplicates, {} gaps",
      report_.steps_done, config_.steps, report_.drops.totalInvalid(), report_.duplicates,
      report_.gaps);
  return report_;
}

void writeCoordinatorReport(const CoordinatorReport& report, const std::string& path) {
  nlohmann::json json = nodeReportJson(report);
  json["steps_fused"] = report.steps_done;
  json["incomplete_fusions"] = report.incomplete_fusions;
  json["late_plans"] = report.late_plans;
  json["off_plan_steps"] = report.off_plan_steps;
  json["contributions_fused"] = report.contributions_fused;
  json["detections_fused"] = report.detections_fused;
  json["duplicates"] = report.duplicates;
  json["gaps"] = report.gaps;
  json["missing_reports"] = report.missing_reports;
  json["late_samples"] = report.late_samples;
  json["rebuilt_at_step"] = report.rebuilt_at_step;
  json["rebuild_seconds"] = report.rebuild_seconds;
  json["agent_losses"] = report.agent_losses;
  json["agent_rejoins"] = report.agent_rejoins;
  nlohmann::json events = nlohmann::json::array();
  for (const PeerEvent& event : report.peer_events) {
    events.push_back({{"robot", event.robot.value},
                      {"event", event.kind},
                      {"step", event.step},
                      {"unix_seconds", event.unix_seconds},
                      {"silent_seconds", event.silent_seconds}});
  }
  json["peer_events"] = events;
  nlohmann::json by_robot = nlohmann::json::object();
  for (const auto& [robot, fused] : report.fused_by_robot) {
    by_robot[std::to_string(robot)] = {{"contributions", fused.contributions},
                                       {"detections", fused.detections}};
  }
  json["fused_by_robot"] = by_robot;
  json["invalid_samples"] = report.drops.totalInvalid();
  json["planning_wall_seconds"] = report.planning_wall_seconds;
  json["loop_wall_seconds"] = report.loop_wall_seconds;
  writeReportJson(path, json);
}

}  // namespace igmpc::runtime
