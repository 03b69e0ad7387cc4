#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "igmpc/constraints/no_go_zone.h"
#include "igmpc/estimation/geolocation_belief.h"
#include "igmpc/models/uav_model.h"
#include "igmpc/objectives/objective.h"
#include "igmpc/sensors/bearing_elevation_camera.h"

namespace igmpc {

/// One UAV as the planner sees it: its model, camera and roll options (Nw values).
struct PlanningUav {
  UavModel model;
  BearingElevationCamera camera;
  std::vector<double> roll_options;  ///< [rad]
};

/// Recursive feasibility: a plan's last pose must leave each UAV a way to keep clear of every
/// zone and the boundary for `decisions` more decisions of `hold_steps` steps each (a cheap
/// search over positions only). Without it a short-sighted plan can fly into a pocket from which
/// every option enters a zone. decisions = 0 switches it off.
/// The default (3 decisions of 4 steps) covers a half turn of a UAV at its bank limit for the
/// shipped scenarios; SPLAM uses the same count of its shorter steps.
struct SafetyLookahead {
  int decisions = 3;
  int hold_steps = 4;
};

/// The N-step prediction of the geolocation mission (eq. 26) under Assumptions I and II: target
/// estimates are held at time k, visibility is predicted from them, information accumulates
/// H^T R^-1 H, and the safe region is fixed over the horizon. A tree-search problem for
/// ExhaustiveTreeSearch (see there for the interface).
class GeolocationPrediction {
 public:
  using Control = double;  ///< Roll command [rad].

  struct Node {
    std::vector<UavPose> poses;
    std::vector<Eigen::Matrix3d> information;  ///< Per target, in belief order.
    int observations = 0;
  };

  /// `arc_samples` is how many sub-points of each step's arc are checked against the zones.
  GeolocationPrediction(std::vector<PlanningUav> uavs, std::vector<UavPose> poses,
                        const GeolocationBelief& belief, SafeRegion safe_region,
                        Objective objective, double step_seconds, int arc_samples = 4,
                        SafetyLookahead safety = {});

  int robotCount() const { return static_cast<int>(uavs_.size()); }
  int targetCount() const { return static_cast<int>(estimates_.size()); }
  std::span<const double> options(int robot) const { return uavs_[robot].roll_options; }
  const Node& root() const { return root_; }
  bool expand(const Node& parent, std::span<const double> joint, int hold_steps,
              Node* child) const;
  /// True if every UAV can still keep clear of the zones after `node` (SafetyLookahead).
  bool viable(const Node& node) const;
  double score(const Node& node) const { return objective_.score(value(node)); }
  double value(const Node& node) const { return objective_.value(node.information); }
  int observations(const Node& node) const { return node.observations; }

  /// Rolls out a whole control sequence `controls[t][i]` from the root; nullopt if any hard
  /// constraint (bank, roll rate, area, no-go zone) is violated. The true objective of a plan.
  std::optional<Node> rollout(const std::vector<std::vector<double>>& controls) const;

  const std::vector<PlanningUav>& uavs() const { return uavs_; }
  const std::vector<Eigen::Vector3d>& estimates() const { return estimates_; }
  const SafeRegion& safeRegion() const { return safe_region_; }
  const Objective& objective() const { return objective_; }
  double stepSeconds() const { return step_seconds_; }
  int arcSamples() const { return arc_samples_; }

 private:
  std::vector<PlanningUav> uavs_;
  std::vector<Eigen::Vector3d> estimates_;
  SafeRegion safe_region_;
  Objective objective_;
  double step_seconds_;
  int arc_samples_;
  SafetyLookahead safety_;
  Node root_;

  /// Moves `pose` one step with `roll`; false if the arc leaves the safe region.
  bool flyStep(const PlanningUav& uav, double roll, UavPose* pose) const;
  bool escapes(const PlanningUav& uav, const UavPose& pose, int decisions_left) const;
};

}  // namespace igmpc
