// SPDX-License-Identifier: Apache-2.0
#include "igmpc/viewer/mission_view.h"

#include <algorithm>

namespace igmpc::viewer {
namespace {

const std::map<int, UavPose> kNoPoses;

std::int64_t sizeOf(const std::map<RobotId, std::set<int>>& steps, RobotId robot) {
  auto found = steps.find(robot);
  return found == steps.end() ? 0 : static_cast<std::int64_t>(found->second.size());
}

}  // namespace

MissionView::MissionView(MissionLayout layout) : layout_(std::move(layout)) {
  for (RobotId robot : layout_.uavs) poses_[robot];
}

void MissionView::setPose(RobotId robot, int step, const UavPose& pose) {
  auto found = poses_.find(robot);
  if (found == poses_.end()) return;
  found->second[step] = pose;
  touched_steps_.insert(step);
  ++version_;
}

void MissionView::setEstimate(EstimateAtStep estimate) {
  const int step = estimate.step;
  estimates_[step] = std::move(estimate);
  touched_steps_.insert(step);
  ++version_;
}

void MissionView::setPlan(PlanView plan) {
  if (!poses_.contains(plan.robot)) return;
  const int step = plan.step;
  auto held = plans_.find(plan.robot);
  plans_by_step_[step][plan.robot] = plan;
  touched_plan_steps_.insert(step);
  if (held == plans_.end() || held->second.step <= step) plans_[plan.robot] = std::move(plan);
  ++version_;
}

void MissionView::noteCommand(RobotId robot, int step, bool fallback) {
  if (!poses_.contains(robot)) return;
  command_steps_[robot].insert(step);
  if (fallback) fallback_steps_[robot].insert(step);
  ++version_;
}

void MissionView::noteHeartbeat(const runtime::HeartbeatSample& heartbeat, double now_seconds) {
  const auto same_process = [&](const ProcessHealth& known) {
    return known.role == heartbeat.role && known.robot == heartbeat.robot;
  };
  if (std::none_of(processes_.begin(), processes_.end(), same_process)) {
    processes_.push_back(ProcessHealth{heartbeat.role, heartbeat.robot});
    // By role, then robot: the order a table shows them in.
    std::sort(processes_.begin(), processes_.end(),
              [](const ProcessHealth& a, const ProcessHealth& b) {
                return std::pair(static_cast<int>(a.role), a.robot ? a.robot->value : -1) <
                       std::pair(static_cast<int>(b.role), b.robot ? b.robot->value : -1);
              });
  }
  const auto same = std::find_if(processes_.begin(), processes_.end(), same_process);
  same->state = heartbeat.state;
  same->step = heartbeat.step;
  same->connected = heartbeat.connected;
  same->last_heard_seconds = now_seconds;
  ++same->heartbeats;
  ++version_;
}

void MissionView::noteStepClock(const runtime::StepClockSample& clock) {
  if (clock.step < clock_.step) return;
  clock_ = StepClockView{clock.step, clock.finished, clock.real_time};
  ++version_;
}

void MissionView::noteViewerDrops(const runtime::DropCounters& drops) {
  if (viewer_drops_ && *viewer_drops_ == drops) return;
  viewer_drops_ = drops;
  ++version_;
}

bool MissionView::stepComplete(int step) const {
  if (!estimates_.contains(step)) return false;
  return std::all_of(poses_.begin(), poses_.end(),
                     [&](const auto& entry) { return entry.second.contains(step); });
}

std::vector<int> MissionView::takeCompletedSteps() {
  std::vector<int> completed;
  for (auto step = touched_steps_.begin(); step != touched_steps_.end();) {
    if (!reported_steps_.contains(*step) && stepComplete(*step)) {
      completed.push_back(*step);
      reported_steps_.insert(*step);
    }
    // A step stays a candidate until it completes (its other half may come later).
    step = reported_steps_.contains(*step) ? touched_steps_.erase(step) : std::next(step);
  }
  return completed;
}

std::vector<int> MissionView::takeCompletedPlanSteps() {
  std::vector<int> completed;
  for (auto step = touched_plan_steps_.begin(); step != touched_plan_steps_.end();) {
    if (!reported_plan_steps_.contains(*step) && !plansOfStep(*step).empty()) {
      completed.push_back(*step);
      reported_plan_steps_.insert(*step);
    }
    step = reported_plan_steps_.contains(*step) ? touched_plan_steps_.erase(step) : std::next(step);
  }
  return completed;
}

const std::map<int, UavPose>& MissionView::poses(RobotId robot) const {
  auto found = poses_.find(robot);
  return found == poses_.end() ? kNoPoses : found->second;
}

std::optional<UavPose> MissionView::pose(RobotId robot, int step) const {
  const std::map<int, UavPose>& of_robot = poses(robot);
  auto found = of_robot.find(step);
  if (found == of_robot.end()) return std::nullopt;
  return found->second;
}

const EstimateAtStep* MissionView::estimate(int step) const {
  auto found = estimates_.find(step);
  return found == estimates_.end() ? nullptr : &found->second;
}

const EstimateAtStep* MissionView::latestEstimate() const {
  return estimates_.empty() ? nullptr : &estimates_.rbegin()->second;
}

std::map<int, std::pair<std::string, double>> MissionView::objectiveSeries() const {
  std::map<int, std::pair<std::string, double>> series;
  for (const auto& [step, estimate] : estimates_) {
    series[step] = {estimate.objective_name, estimate.objective_value};
  }
  return series;
}

std::vector<PlanView> MissionView::plansOfStep(int step) const {
  auto found = plans_by_step_.find(step);
  if (found == plans_by_step_.end() || found->second.size() != layout_.uavs.size()) return {};
  std::vector<PlanView> plans;
  for (RobotId robot : layout_.uavs) plans.push_back(found->second.at(robot));
  return plans;
}

const PlanView* MissionView::planInForce(RobotId robot, int step) const {
  for (auto at = plans_by_step_.upper_bound(step); at != plans_by_step_.begin();) {
    --at;
    auto plan = at->second.find(robot);
    if (plan != at->second.end()) return &plan->second;
  }
  return nullptr;
}

std::int64_t MissionView::commands(RobotId robot) const { return sizeOf(command_steps_, robot); }

std::int64_t MissionView::fallbackSteps(RobotId robot) const {
  return sizeOf(fallback_steps_, robot);
}

std::int64_t MissionView::plansReceived(RobotId robot) const {
  return std::count_if(plans_by_step_.begin(), plans_by_step_.end(),
                       [&](const auto& at) { return at.second.contains(robot); });
}

std::int64_t MissionView::latePlans(RobotId robot) const {
  auto fallbacks = fallback_steps_.find(robot);
  if (fallbacks == fallback_steps_.end()) return 0;
  return std::count_if(fallbacks->second.begin(), fallbacks->second.end(), [&](int step) {
    auto plans = plans_by_step_.find(step);
    return plans != plans_by_step_.end() && plans->second.contains(robot);
  });
}

std::int64_t MissionView::offPlanSteps(RobotId robot) const {
  std::int64_t off = 0;
  for (const auto& [step, plans] : plans_by_step_) {
    auto plan = plans.find(robot);
    if (plan == plans.end() || plan->second.rolls.empty()) continue;
    const std::optional<UavPose> next = pose(robot, step + 1);
    // Exact: the roll goes from the plan through the agent's command to the simulator unchanged.
    if (next && next->roll != plan->second.rolls.front()) ++off;
  }
  return off;
}

int MissionView::latestPoseStep() const {
  int latest = -1;
  if (poses_.empty()) return latest;
  for (auto step = poses_.begin()->second.rbegin(); step != poses_.begin()->second.rend(); ++step) {
    if (std::all_of(poses_.begin(), poses_.end(),
                    [&](const auto& entry) { return entry.second.contains(step->first); })) {
      return step->first;
    }
  }
  return latest;
}

}  // namespace igmpc::viewer
