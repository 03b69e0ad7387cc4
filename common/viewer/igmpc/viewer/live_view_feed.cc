// SPDX-License-Identifier: Apache-2.0
#include "igmpc/viewer/live_view_feed.h"

#include <algorithm>
#include <span>
#include <type_traits>
#include <variant>

#include "igmpc/mission/objective_schedule.h"

namespace igmpc::viewer {

MissionLayout missionLayout(const GeolocationMissionConfig& config) {
  MissionLayout layout;
  layout.scenario = config.name;
  layout.steps = config.steps;
  layout.step_seconds = config.step_seconds;
  layout.area = config.area;
  for (const GeolocationUavConfig& uav : config.uavs) layout.uavs.push_back(uav.id);
  for (const GeolocationTargetConfig& target : config.targets) layout.targets.push_back(target.id);
  return layout;
}

LiveViewFeed::LiveViewFeed(GeolocationMissionConfig config) : config_(std::move(config)) {}

EstimateAtStep LiveViewFeed::estimateOf(int step, const GeolocationBelief& belief) const {
  EstimateAtStep estimate;
  estimate.step = step;
  std::vector<Eigen::Matrix3d> blocks;
  for (const TargetBelief& target : belief.targets()) {
    const Eigen::Matrix3d covariance = target.covariance();
    estimate.targets.push_back(TargetView{target.id, target.estimate, covariance});
    estimate.zones.push_back(NoGoZone::fromCovariance(target.id, target.estimate.head<2>(),
                                                      covariance.topLeftCorner<2, 2>(),
                                                      config_.safety_distance));
    blocks.push_back(target.information);
  }
  const Objective objective =
      objectiveAt(config_.objective_schedule, MatrixKind::kInformation, step);
  estimate.objective_name = objective.name();
  estimate.objective_value = objective.value(std::span<const Eigen::Matrix3d>(blocks));
  return estimate;
}

std::vector<Eigen::Vector2d> LiveViewFeed::planPath(RobotId robot, const UavPose& start,
                                                    const std::vector<double>& rolls) const {
  auto uav =
      std::find_if(config_.uavs.begin(), config_.uavs.end(),
                   [&](const GeolocationUavConfig& candidate) { return candidate.id == robot; });
  std::vector<Eigen::Vector2d> path{{start.x, start.y}};
  if (uav == config_.uavs.end()) return path;
  const UavModel model(uav->model);
  const double dt = config_.step_seconds / kPlanPointsPerStep;
  UavPose pose = start;
  for (double roll : rolls) {
    for (int point = 0; point < kPlanPointsPerStep; ++point) {
      pose = model.propagate(pose, roll, dt);
      path.emplace_back(pose.x, pose.y);
    }
  }
  return path;
}

void LiveViewFeed::apply(const runtime::Sample& sample, double now_seconds,
                         MissionView& view) const {
  std::visit(
      [&](const auto& received) {
        using Type = std::decay_t<decltype(received)>;
        if constexpr (std::is_same_v<Type, runtime::UavPoseSample>) {
          view.setPose(received.robot, received.step, received.pose);
        } else if constexpr (std::is_same_v<Type, runtime::FusedEstimateSample>) {
          view.setEstimate(estimateOf(received.step, received.belief));
        } else if constexpr (std::is_same_v<Type, runtime::PlanSample>) {
          PlanView plan{received.robot, received.step, received.rolls, {}};
          if (const std::optional<UavPose> start = view.pose(received.robot, received.step)) {
            plan.path = planPath(received.robot, *start, received.rolls);
          }
          view.setPlan(std::move(plan));
        } else if constexpr (std::is_same_v<Type, runtime::CommandSample>) {
          view.noteCommand(received.robot, received.step, received.fallback);
        } else if constexpr (std::is_same_v<Type, runtime::HeartbeatSample>) {
          // Viewers (this one, with --announce) are not processes of the mission.
          if (received.role != runtime::Role::kViewer) view.noteHeartbeat(received, now_seconds);
        } else if constexpr (std::is_same_v<Type, runtime::StepClockSample>) {
          view.noteStepClock(received);
        }
      },
      sample);
}

}  // namespace igmpc::viewer
