// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <vector>

namespace igmpc::report {

/// The planar path a UAV flew between two recorded poses. Over one step it holds its roll, so it
/// flies a coordinated turn at constant speed and turn rate (integrateCoordinatedTurn,
/// common/core/igmpc/models/uav_model.h): a circular arc whose swept angle is the heading change
/// of the step. run.json holds the poses but not the airspeed, so the arc is rebuilt from what it
/// has: the circle through both recorded positions that sweeps the recorded heading change. It
/// passes through both poses exactly and leaves the first along its heading (for a turn flown as
/// the model flies it, the chord points along the heading plus half the swept angle).
struct FlownArc {
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< Position at step k [m].
  Eigen::Vector2d end = Eigen::Vector2d::Zero();    ///< Position at step k + 1 [m].
  /// Heading change over the step, wrapped to (-pi, pi] [rad]; positive turns left
  /// (counter-clockwise, roll positive).
  double swept = 0.0;

  /// The arc between geolocation poses (x, y, altitude, heading, roll) of steps k and k + 1
  /// (at least 4 numbers each). Throws InvalidArgument if one is shorter.
  static FlownArc between(const std::vector<double>& pose, const std::vector<double>& next);

  /// The point a fraction `fraction` in [0, 1] of the way along the arc [m]: `start` at 0, `end`
  /// at 1 (exactly), on the circle in between.
  Eigen::Vector2d pointAt(double fraction) const;
  /// Radius of the circle [m]; infinity for a straight step (no heading change).
  double radius() const;
  /// Heading of the path at `start`: the chord's direction minus half the swept angle [rad].
  double startHeading() const;
};

/// The flown arcs of a geolocation robot's recorded poses, one per step 0..T-1 whose two poses are
/// finite. Throws InvalidArgument if a pose has fewer than 4 numbers.
std::vector<FlownArc> flownArcs(const std::vector<std::vector<double>>& poses);

}  // namespace igmpc::report
