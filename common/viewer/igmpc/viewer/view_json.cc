// SPDX-License-Identifier: Apache-2.0
#include "igmpc/viewer/view_json.h"

#include "igmpc/viewer/confidence_ellipse.h"

namespace igmpc::viewer {
namespace {

using nlohmann::json;

json poseJson(RobotId robot, const UavPose& pose) {
  return {{"robot", robot.value},    {"x", pose.x},      {"y", pose.y}, {"altitude", pose.altitude},
          {"heading", pose.heading}, {"roll", pose.roll}};
}

json targetJson(const TargetView& target) {
  json ellipse = nullptr;
  if (target.covariance) {
    const ConfidenceEllipse e = confidenceEllipse95(target.covariance->topLeftCorner<2, 2>());
    ellipse = {
        {"semi_major", e.semi_major}, {"semi_minor", e.semi_minor}, {"orientation", e.orientation}};
  }
  return {{"target", target.id.value},
          {"x", target.estimate.x()},
          {"y", target.estimate.y()},
          {"z", target.estimate.z()},
          {"ellipse", ellipse}};
}

json zonesOf(const EstimateAtStep* estimate) {
  json zones = json::array();
  if (estimate == nullptr) return zones;
  for (const NoGoZone& zone : estimate->zones) {
    zones.push_back({{"target", zone.feature.value},
                     {"x", zone.centre.x()},
                     {"y", zone.centre.y()},
                     {"radius", zone.radius}});
  }
  return zones;
}

json targetsOf(const EstimateAtStep* estimate) {
  json targets = json::array();
  if (estimate == nullptr) return targets;
  for (const TargetView& target : estimate->targets) targets.push_back(targetJson(target));
  return targets;
}

json planJson(const PlanView& plan) {
  json path = json::array();
  for (const Eigen::Vector2d& point : plan.path) path.push_back({point.x(), point.y()});
  return {{"robot", plan.robot.value}, {"step", plan.step}, {"rolls", plan.rolls}, {"path", path}};
}

// What the viewer knows of a UAV's plans and commands (MissionView's counts).
void addUavCounts(const MissionView& view, RobotId robot, json& uav) {
  uav["commands"] = view.commands(robot);
  uav["fallback_steps"] = view.fallbackSteps(robot);
  uav["plans"] = view.plansReceived(robot);
  uav["late_plans"] = view.latePlans(robot);
  uav["off_plan_steps"] = view.offPlanSteps(robot);
}

// {"total", "invalid", "foreign_mission", "duplicate", "counts": [{"topic", "reason", "count"}]}
// (only the non-zero counts), or null if the view has none (a replay).
json viewerDropsJson(const std::optional<runtime::DropCounters>& drops) {
  if (!drops) return nullptr;
  json counts = json::array();
  std::int64_t total = 0;
  for (int topic = 0; topic < runtime::kTopicCount; ++topic) {
    for (int reason = 0; reason < runtime::kDropReasonCount; ++reason) {
      const auto t = static_cast<runtime::Topic>(topic);
      const auto r = static_cast<runtime::DropReason>(reason);
      const std::int64_t count = drops->count(t, r);
      if (count == 0) continue;
      total += count;
      counts.push_back({{"topic", runtime::topicShortName(t)},
                        {"reason", runtime::dropReasonName(r)},
                        {"count", count}});
    }
  }
  return {{"total", total},
          {"invalid", drops->totalInvalid()},
          {"foreign_mission", drops->total(runtime::DropReason::kForeignMission)},
          {"duplicate", drops->total(runtime::DropReason::kDuplicate)},
          {"counts", counts}};
}

json layoutJson(const MissionLayout& layout) {
  json uavs = json::array();
  for (RobotId robot : layout.uavs) uavs.push_back(robot.value);
  json targets = json::array();
  for (TargetId target : layout.targets) targets.push_back(target.value);
  return {{"scenario", layout.scenario},
          {"steps", layout.steps},
          {"step_seconds", layout.step_seconds},
          {"area",
           {{"min_x", layout.area.min_corner.x()},
            {"min_y", layout.area.min_corner.y()},
            {"max_x", layout.area.max_corner.x()},
            {"max_y", layout.area.max_corner.y()}}},
          {"uavs", uavs},
          {"targets", targets}};
}

}  // namespace

json snapshotJson(const MissionView& view, double now_seconds) {
  json uavs = json::array();
  for (RobotId robot : view.layout().uavs) {
    json path = json::array();
    json pose = nullptr;
    for (const auto& [step, at] : view.poses(robot)) {
      path.push_back({at.x, at.y});
      pose = poseJson(robot, at);
      pose["step"] = step;
    }
    auto plan = view.plans().find(robot);
    json uav = {{"robot", robot.value},
                {"pose", pose},
                {"path", path},
                {"plan", plan == view.plans().end() ? json(nullptr) : planJson(plan->second)}};
    addUavCounts(view, robot, uav);
    uavs.push_back(std::move(uav));
  }
  const EstimateAtStep* estimate = view.latestEstimate();
  json objective = json::array();
  for (const auto& [step, value] : view.objectiveSeries()) {
    objective.push_back({{"step", step}, {"name", value.first}, {"value", value.second}});
  }
  const StepClockView& clock = view.stepClock();
  return {{"type", "snapshot"},
          {"mission", layoutJson(view.layout())},
          {"step", view.latestPoseStep()},
          {"clock",
           {{"step", clock.step}, {"finished", clock.finished}, {"real_time", clock.real_time}}},
          {"estimate_step", estimate == nullptr ? -1 : estimate->step},
          {"uavs", uavs},
          {"targets", targetsOf(estimate)},
          {"zones", zonesOf(estimate)},
          {"objective", objective},
          {"health", healthJson(view, now_seconds)}};
}

json uavPosesJson(const MissionView& view, int step) {
  json uavs = json::array();
  for (RobotId robot : view.layout().uavs) {
    if (const std::optional<UavPose> pose = view.pose(robot, step)) {
      uavs.push_back(poseJson(robot, *pose));
    }
  }
  return {{"step", step}, {"uavs", uavs}};
}

json targetEstimatesJson(const MissionView& view, int step) {
  return {{"step", step}, {"targets", targetsOf(view.estimate(step))}};
}

json noGoZonesJson(const MissionView& view, int step) {
  return {{"step", step}, {"zones", zonesOf(view.estimate(step))}};
}

json objectiveJson(const MissionView& view, int step) {
  const EstimateAtStep* estimate = view.estimate(step);
  if (estimate == nullptr) return {{"step", step}, {"name", ""}, {"value", nullptr}};
  return {{"step", step}, {"name", estimate->objective_name}, {"value", estimate->objective_value}};
}

json plansJson(const MissionView& view, int step) {
  json plans = json::array();
  for (const PlanView& plan : view.plansOfStep(step)) plans.push_back(planJson(plan));
  return {{"step", step}, {"plans", plans}};
}

json healthJson(const MissionView& view, double now_seconds) {
  json processes = json::array();
  for (const ProcessHealth& process : view.processes()) {
    processes.push_back({{"role", runtime::roleName(process.role)},
                         {"robot", process.robot ? json(process.robot->value) : json(nullptr)},
                         {"state", runtime::nodeStateName(process.state)},
                         {"step", process.step},
                         {"connected", process.connected},
                         {"age_seconds", now_seconds - process.last_heard_seconds},
                         {"heartbeats", process.heartbeats}});
  }
  json uavs = json::array();
  for (RobotId robot : view.layout().uavs) {
    json uav = {{"robot", robot.value}};
    addUavCounts(view, robot, uav);
    uavs.push_back(std::move(uav));
  }
  return {{"processes", processes},
          {"uavs", uavs},
          {"viewer_drops", viewerDropsJson(view.viewerDrops())}};
}

}  // namespace igmpc::viewer
