// SPDX-License-Identifier: Apache-2.0
#include "igmpc/constraints/no_go_zone.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace igmpc {

NoGoZone NoGoZone::fromCovariance(TargetId feature, const Eigen::Vector2d& centre,
                                  const Eigen::Matrix2d& horizontal_covariance,
                                  double safety_distance) {
  // Largest eigenvalue of a symmetric 2x2 in closed form.
  const double a = horizontal_covariance(0, 0);
  const double b = 0.5 * (horizontal_covariance(0, 1) + horizontal_covariance(1, 0));
  const double c = horizontal_covariance(1, 1);
  const double largest = 0.5 * (a + c) + std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  NoGoZone zone;
  zone.feature = feature;
  zone.centre = centre;
  zone.radius = kConfidence95Scale2d * std::sqrt(std::max(largest, 0.0)) + safety_distance;
  return zone;
}

bool NoGoZone::contains(const Eigen::Vector2d& point) const {
  return (point - centre).squaredNorm() < radius * radius;
}

bool NoGoZone::intersectsSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  const Eigen::Vector2d direction = b - a;
  const double length2 = direction.squaredNorm();
  double t = length2 > 0.0 ? (centre - a).dot(direction) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return contains(a + t * direction);
}

double WorkingArea::distanceOutside(const Eigen::Vector2d& point) const {
  const Eigen::Vector2d below = (min_corner - point).cwiseMax(0.0);
  const Eigen::Vector2d above = (point - max_corner).cwiseMax(0.0);
  return (below + above).norm();
}

bool WorkingArea::contains(const Eigen::Vector2d& point) const {
  return (point.array() >= min_corner.array()).all() && (point.array() <= max_corner.array()).all();
}

SafeRegion::SafeRegion(WorkingArea area, std::vector<NoGoZone> zones)
    : area_(std::move(area)), zones_(std::move(zones)) {}

bool SafeRegion::contains(const Eigen::Vector2d& point) const {
  if (!area_.contains(point)) return false;
  return std::none_of(zones_.begin(), zones_.end(),
                      [&](const NoGoZone& zone) { return zone.contains(point); });
}

bool SafeRegion::containsPath(std::span<const Eigen::Vector2d> points) const {
  if (points.empty()) return true;
  if (area_.contains(points[0])) {
    for (const Eigen::Vector2d& point : points) {
      if (!area_.contains(point)) return false;  // the box is convex: vertices suffice
    }
  } else {
    // Pushed outside (process noise, a corrected estimate): it must not go farther out.
    double previous = area_.distanceOutside(points[0]);
    for (std::size_t i = 1; i < points.size(); ++i) {
      const double distance = area_.distanceOutside(points[i]);
      if (distance > previous) return false;
      previous = distance;
    }
  }
  for (const NoGoZone& zone : zones_) {
    if (zone.contains(points[0])) {
      double previous = (points[0] - zone.centre).squaredNorm();
      for (std::size_t i = 1; i < points.size(); ++i) {
        const double distance = (points[i] - zone.centre).squaredNorm();
        if (distance < previous) return false;
        previous = distance;
      }
      continue;
    }
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      if (zone.intersectsSegment(points[i], points[i + 1])) return false;
    }
  }
  return true;
}

}  // namespace igmpc
