// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "igmpc/core/ids.h"

namespace igmpc {

/// sqrt of the 95% quantile of the chi-square distribution with 2 degrees of freedom: the scale of
/// the 95% confidence ellipse of a 2D Gaussian.
constexpr double kConfidence95Scale2d = 2.447746830680816;

/// A disc the robots must not enter (Sections 4.1 and 4.2.2): centred on a feature's estimate,
/// with radius = the major semi-axis of the 95% confidence ellipse of the horizontal marginal of
/// its covariance plus a safety distance. It shrinks as information about the feature grows.
struct NoGoZone {
  TargetId feature;                                  ///< The feature (target) it surrounds.
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< The feature's (x, y) estimate [m].
  double radius = 0.0;                               ///< [m].

  /// The zone for a feature with horizontal (x, y) covariance block `horizontal_covariance`.
  static NoGoZone fromCovariance(TargetId feature, const Eigen::Vector2d& centre,
                                 const Eigen::Matrix2d& horizontal_covariance,
                                 double safety_distance);

  /// True if `point` is strictly inside the disc.
  bool contains(const Eigen::Vector2d& point) const;
  /// True if any point of the straight segment a-b lies inside the zone.
  bool intersectsSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
};

/// The working area: an axis-aligned box the robots must stay inside.
struct WorkingArea {
  /// (x, y) of the lower corner [m]; by default the box is in effect the whole plane.
  Eigen::Vector2d min_corner = Eigen::Vector2d::Constant(-1e18);
  /// (x, y) of the upper corner [m].
  Eigen::Vector2d max_corner = Eigen::Vector2d::Constant(1e18);

  /// True if `point` is inside the box or on its boundary.
  bool contains(const Eigen::Vector2d& point) const;
  /// Euclidean distance from the point to the box; 0 inside.
  double distanceOutside(const Eigen::Vector2d& point) const;
};

/// The hard state constraints X(k+1) of eq. 2 for a planning step: the working area and every
/// no-go zone, fixed over the horizon (Assumption I).
class SafeRegion {
 public:
  SafeRegion() = default;
  /// The region inside `area` and outside every zone of `zones`.
  SafeRegion(WorkingArea area, std::vector<NoGoZone> zones);

  /// The working area.
  const WorkingArea& area() const { return area_; }
  /// The no-go zones.
  const std::vector<NoGoZone>& zones() const { return zones_; }

  /// True if `point` is inside the area and outside every zone.
  bool contains(const Eigen::Vector2d& point) const;
  /// True if the polyline through `points` stays inside the area and outside every zone. A path
  /// that starts outside the area must not get farther from it. A zone
  /// that already contains the first point (it grew or moved over the robot when the estimate
  /// changed) only demands that the path does not go deeper: no point may be nearer its centre
  /// than the previous one, so an escaping robot is never trapped.
  bool containsPath(std::span<const Eigen::Vector2d> points) const;

 private:
  WorkingArea area_;
  std::vector<NoGoZone> zones_;
};

}  // namespace igmpc
