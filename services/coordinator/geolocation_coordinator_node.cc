#include "services/coordinator/geolocation_coordinator_node.h"

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>

#include "igmpc/core/error.h"
#include "igmpc/dds/mission_ids.h"
#include "igmpc/dds/peak_memory.h"
#include "igmpc/dds/heartbeat_sender.h"
#include "igmpc/dds/report_file.h"
#include "igmpc/dds/stop_signal.h"
#include "igmpc/logging.h"
#include "igmpc/mission/geolocation_recorder.h"
#include "igmpc/mission/geolocation_step.h"
#include "igmpc/planning/geolocation_planner.h"

namespace igmpc::runtime {
namespace {

constexpr auto kPollPeriod = std::chrono::milliseconds(100);

Clock::duration seconds(double value) {
  return std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(std::min(value, 1e9)));
}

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
  if (!(liveliness_timeout_seconds > 0.0)) return "liveliness_timeout_seconds: must be > 0";
  if (!(heartbeat_period_seconds > 0.0 && heartbeat_period_seconds < liveliness_timeout_seconds)) {
    return "heartbeat_period_seconds: must be in (0, liveliness_timeout_seconds)";
  }
  return {};
}

GeolocationCoordinatorNode::GeolocationCoordinatorNode(const GeolocationMissionConfig& config,
                                                       dds::Transport& transport,
                                                       CoordinatorNodeOptions options,
                                                       GeolocationRefiner* refiner)
    : config_(config),
      options_(options),
      refiner_(refiner),
      endpoint_(transport, dds::missionIds(config)) {
  if (const std::string error = options_.validate(); !error.empty()) {
    throw InvalidArgument("CoordinatorNodeOptions: " + error);
  }
}

void GeolocationCoordinatorNode::handle(const dds::Sample& sample) {
  if (const auto* heartbeat = std::get_if<dds::HeartbeatSample>(&sample)) {
    peers_.record(*heartbeat, Clock::now());
  } else if (const auto* pose = std::get_if<dds::UavPoseSample>(&sample)) {
    poses_[pose->step][pose->robot.value] = pose->pose;
  } else if (const auto* camera = std::get_if<dds::CameraObservationsSample>(&sample)) {
    observations_[camera->step][camera->robot.value] = camera->observations;
  } else if (const auto* contribution = std::get_if<dds::ContributionSample>(&sample)) {
    const InformationContribution& value = contribution->contribution;
    if (!ledger_.admit(value.robot, contribution->sequence_number)) {
      duplicates_.record(dds::Topic::kContribution, dds::DropReason::kDuplicate);
      log()->debug("coordinator: duplicate contribution {} of robot {} ignored",
                   contribution->sequence_number, value.robot.value);
      return;
    }
    contributions_[value.step].push_back(value);
  } else if (const auto* detection = std::get_if<dds::DetectionSample>(&sample)) {
    const CameraObservation& value = detection->observation;
    if (!ledger_.admit(value.robot, detection->sequence_number)) {
      duplicates_.record(dds::Topic::kDetection, dds::DropReason::kDuplicate);
      return;
    }
    detections_[value.step].push_back(value);
  } else if (const auto* report = std::get_if<dds::StepReportSample>(&sample)) {
    if (const std::int64_t skipped = ledger_.report(*report); skipped > 0) {
      log()->warn("coordinator: robot {} skipped {} sequence numbers before step {}",
                  report->robot.value, skipped, report->step);
    }
  }
}

template <typename Done>
bool GeolocationCoordinatorNode::waitFor(Done done, Clock::time_point until) {
  while (!done()) {
    if (dds::stopRequested() || Clock::now() >= until || simulatorGone()) return false;
    if (auto sample = endpoint_.next(std::min(until, Clock::now() + kPollPeriod))) {
      handle(*sample);
    }
  }
  return true;
}

bool GeolocationCoordinatorNode::simulatorGone() const {
  if (!peers_.seen(dds::Role::kSimulator)) {
    return Clock::now() - started_ > seconds(options_.simulator_timeout_seconds);
  }
  return peers_.state(dds::Role::kSimulator) == dds::NodeState::kStopping ||
         !peers_.heardWithin(dds::Role::kSimulator, RobotId(-1), Clock::now(),
                             options_.simulator_timeout_seconds);
}

bool GeolocationCoordinatorNode::agentAbsent(RobotId robot) const {
  // A finished agent sent everything before finishing: its samples are still on their way.
  if (!peers_.seen(dds::Role::kAgent, robot)) {
    return Clock::now() - started_ > seconds(options_.startup_grace_seconds);
  }
  return peers_.state(dds::Role::kAgent, robot) == dds::NodeState::kStopping ||
         !peers_.heardWithin(dds::Role::kAgent, robot, Clock::now(),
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
    if (!ledger_.complete(uav.id, step) && !agentAbsent(uav.id)) return false;
  }
  return true;
}

void GeolocationCoordinatorNode::publishPlans(int step, const GeolocationPlanningResult& result,
                                              const std::vector<double>& first_controls) {
  for (std::size_t i = 0; i < config_.uavs.size(); ++i) {
    dds::PlanSample plan{config_.uavs[i].id, step, {}};
    for (const std::vector<double>& joint : result.plan.controls) plan.rolls.push_back(joint[i]);
    if (plan.rolls.empty()) plan.rolls.push_back(first_controls[i]);
    if (plan.rolls.size() > dds::kMaxPlanSteps) plan.rolls.resize(dds::kMaxPlanSteps);
    endpoint_.publish(plan);
  }
}

CoordinatorReport GeolocationCoordinatorNode::run() {
  started_ = Clock::now();
  for (dds::Topic topic :
       {dds::Topic::kUavPose, dds::Topic::kCameraObservations, dds::Topic::kContribution,
        dds::Topic::kDetection, dds::Topic::kStepReport, dds::Topic::kHeartbeat}) {
    endpoint_.subscribe(topic);
  }
  endpoint_.advertise(dds::Topic::kFusedEstimate);
  endpoint_.advertise(dds::Topic::kPlan);
  dds::SampleValidator& validator = endpoint_.validator();
  // Contributions exist from step 1 on; anything older is a replay.
  for (dds::Topic topic : {dds::Topic::kContribution, dds::Topic::kDetection,
                           dds::Topic::kStepReport, dds::Topic::kCameraObservations}) {
    validator.setOldestStep(topic, 1);
  }
  dds::HeartbeatSender heartbeat(
      endpoint_.transport(),
      {dds::Role::kCoordinator, RobotId(-1), 0, dds::NodeState::kRunning, config_.name},
      options_.heartbeat_period_seconds);

  const GeolocationPlanner planner(geolocationPlannerConfig(config_), refiner_);
  GeolocationBelief belief = initialGeolocationBelief(config_);
  std::mt19937_64 random(MissionSeeds::from(config_.seed).planner);
  GeolocationRecorder recorder(config_);
  log()->info("coordinator: {} in {} mode, strategy {}{}", config_.name,
              dds::stepModeName(options_.mode), strategyName(config_.planner.strategy),
              refiner_ != nullptr ? " with refinement" : "");

  auto posesOf = [&](int step) {
    std::vector<UavPose> poses;
    for (const GeolocationUavConfig& uav : config_.uavs) {
      poses.push_back(poses_.at(step).at(uav.id.value));
    }
    return poses;
  };

  if (!waitFor([&] { return stepObserved(0); }, Clock::time_point::max())) {
    report_.stopped = dds::stopRequested();
    log()->error("coordinator: no poses of step 0 (simulator gone or stopped)");
    report_.counts = endpoint_.counts();
    report_.drops = endpoint_.drops();
    return report_;
  }
  std::vector<UavPose> poses = posesOf(0);
  recorder.recordState(0, poses, belief);
  recorder.recordInitialZones(planner.safeRegion(belief));
  endpoint_.publish(dds::FusedEstimateSample{0, belief});

  Plan<double> previous;  // the last step's plan (empty before the first), as in igmpc run
  for (int k = 0; k < config_.steps; ++k) {
    heartbeat.update(k, dds::NodeState::kRunning);
    const Objective objective =
        objectiveAt(config_.objective_schedule, MatrixKind::kInformation, k);
    double budget = config_.planner.deadline_seconds;
    if (options_.mode == dds::StepMode::kRealTime) {
      budget = std::min(budget, options_.real_time_plan_fraction * config_.step_seconds);
    }
    const auto plan_start = Clock::now();
    const GeolocationPlanningResult result =
        planner.plan(poses, belief, objective, random, Deadline::in(budget), &previous);
    previous = result.plan;
    const double planning_seconds = secondsSince(plan_start);
    const std::vector<double> controls = planner.firstControls(result, poses);
    publishPlans(k, result, controls);
    const auto plans_published = Clock::now();
    report_.planning_wall_seconds.push_back(planning_seconds);
    if (options_.mode == dds::StepMode::kRealTime && planning_seconds > budget) {
      ++report_.late_plans;
    }

    // Step k + 1: the simulator's poses and observations, then every agent's contributions.
    const int next = k + 1;
    if (!waitFor([&] { return stepObserved(next); }, Clock::time_point::max())) break;
    const Clock::time_point observed = Clock::now();
    const Clock::time_point fusion_deadline =
        options_.mode == dds::StepMode::kLockstep
            ? observed + seconds(options_.contribution_timeout_seconds)
            : observed + seconds(options_.real_time_fusion_fraction * config_.step_seconds);
    const bool complete = waitFor([&] { return contributionsComplete(next); }, fusion_deadline);
    if (dds::stopRequested()) break;
    std::int64_t missing = 0;
    for (const GeolocationUavConfig& uav : config_.uavs) {
      if (ledger_.complete(uav.id, next)) continue;
      const std::vector<std::int64_t> numbers = ledger_.missing(uav.id, next);
      missing += static_cast<std::int64_t>(numbers.size());
      log()->warn("coordinator: step {} fused without robot {}'s {}", next, uav.id.value,
                  ledger_.hasReport(uav.id, next)
                      ? std::to_string(numbers.size()) + " missing contributions"
                      : std::string("step report"));
    }
    ledger_.noteGaps(missing);
    report_.incomplete_fusions += complete ? 0 : 1;

    const std::vector<UavPose> next_poses = posesOf(next);
    std::vector<double> applied;
    for (const UavPose& pose : next_poses) applied.push_back(pose.roll);
    recorder.recordPlanning(result, planning_seconds,
                            !planner.feasibleStep(poses, belief, applied));
    recorder.recordControls(applied);
    std::vector<CameraObservation> observations;
    std::map<int, RobotView> views;
    for (std::size_t i = 0; i < config_.uavs.size(); ++i) {
      const RobotId id = config_.uavs[i].id;
      const std::vector<CameraObservation>& own = observations_.at(next).at(id.value);
      observations.insert(observations.end(), own.begin(), own.end());
      views[id.value] = {&planner.config().uavs[i].camera, next_poses[i]};
    }
    recorder.recordObservations(observations);
    const std::vector<InformationContribution>& step_contributions = contributions_[next];
    const std::vector<CameraObservation>& step_detections = detections_[next];
    belief = fuseStep(belief, step_contributions, step_detections, views, config_.initialisation);
    report_.contributions_fused += static_cast<std::int64_t>(step_contributions.size());
    report_.detections_fused += static_cast<std::int64_t>(step_detections.size());
    recorder.recordState(next, next_poses, belief);
    endpoint_.publish(dds::FusedEstimateSample{next, belief});
    report_.loop_wall_seconds.push_back(secondsSince(plans_published));
    report_.steps_fused = next;

    // Anything about a fused step is now stale.
    for (dds::Topic topic :
         {dds::Topic::kContribution, dds::Topic::kDetection, dds::Topic::kStepReport,
          dds::Topic::kCameraObservations, dds::Topic::kUavPose}) {
      validator.setOldestStep(topic, next + 1);
    }
    poses_.erase(k);
    observations_.erase(next);
    contributions_.erase(next);
    detections_.erase(next);
    poses = next_poses;
    log()->debug("coordinator: step {} fused ({} contributions, {} detections)", next,
                 step_contributions.size(), step_detections.size());
  }
  report_.completed = report_.steps_fused == config_.steps;
  report_.stopped = dds::stopRequested();
  if (report_.completed) record_ = recorder.finish(belief, planner.safeRegion(belief));
  heartbeat.update(report_.steps_fused,
                   report_.completed ? dds::NodeState::kFinished : dds::NodeState::kStopping);
  endpoint_.transport().flush(report_.completed ? std::chrono::milliseconds(5000)
                                                : std::chrono::milliseconds(500));
  report_.duplicates = ledger_.duplicates();
  report_.gaps = ledger_.gaps();
  report_.counts = endpoint_.counts();
  report_.drops = endpoint_.drops();
  report_.drops.add(duplicates_);
  log()->info(
      "coordinator: {} of {} steps fused, {} invalid samples dropped, {} duplicates, {} gaps",
      report_.steps_fused, config_.steps, report_.drops.totalInvalid(), report_.duplicates,
      report_.gaps);
  return report_;
}

void writeCoordinatorReport(const CoordinatorReport& report, const std::string& path) {
  nlohmann::json json;
  json["completed"] = report.completed;
  json["stopped"] = report.stopped;
  json["peak_rss_kib"] = dds::peakResidentSetKib();
  json["steps_fused"] = report.steps_fused;
  json["incomplete_fusions"] = report.incomplete_fusions;
  json["late_plans"] = report.late_plans;
  json["contributions_fused"] = report.contributions_fused;
  json["detections_fused"] = report.detections_fused;
  json["duplicates"] = report.duplicates;
  json["gaps"] = report.gaps;
  json["invalid_samples"] = report.drops.totalInvalid();
  json["planning_wall_seconds"] = report.planning_wall_seconds;
  json["loop_wall_seconds"] = report.loop_wall_seconds;
  json["messages"] = nlohmann::json::parse(report.counts.toJson());
  json["drops"] = nlohmann::json::parse(report.drops.toJson());
  dds::writeFileAtomically(path, json.dump(2) + "\n");
}

}  // namespace igmpc::runtime
