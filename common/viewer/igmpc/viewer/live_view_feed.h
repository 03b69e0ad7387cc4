// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/runtime/samples.h"
#include "igmpc/viewer/mission_view.h"

namespace igmpc::viewer {

/// The layout of the mission `config` describes.
MissionLayout missionLayout(const GeolocationMissionConfig& config);

/// Turns the samples a read-only observer receives into MissionView updates: poses, the fused
/// estimate with its covariances, the paper's no-go zones (NoGoZone::fromCovariance with the
/// mission's safety distance, as the planner draws them) and the objective in force (as the
/// coordinator records it), each UAV's plan flown forward through its model, commands, the
/// step clock and heartbeats. Samples of other topics are ignored.
class LiveViewFeed {
 public:
  explicit LiveViewFeed(GeolocationMissionConfig config);

  /// Applies one sample received at `now_seconds` (on the caller's clock) to `view`.
  void apply(const runtime::Sample& sample, double now_seconds, MissionView& view) const;

  /// The estimate, zones and objective of the fused belief of `step`.
  EstimateAtStep estimateOf(int step, const GeolocationBelief& belief) const;
  /// Where `rolls` lead from `start` (x, y) [m]: the start, then kPlanPointsPerStep points per
  /// step.
  std::vector<Eigen::Vector2d> planPath(RobotId robot, const UavPose& start,
                                        const std::vector<double>& rolls) const;

  /// Points of a plan's path per step, so its turns are drawn as arcs.
  static constexpr int kPlanPointsPerStep = 4;

 private:
  GeolocationMissionConfig config_;
};

}  // namespace igmpc::viewer
