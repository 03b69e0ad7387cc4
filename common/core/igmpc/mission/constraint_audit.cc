// SPDX-License-Identifier: Apache-2.0
#include "igmpc/mission/constraint_audit.h"

#include <algorithm>

#include "igmpc/core/error.h"

namespace igmpc {

const char* violationCauseName(ViolationCause cause) {
  switch (cause) {
    case ViolationCause::kAvoidable:
      return "avoidable";
    case ViolationCause::kStartInside:
      return "start_inside";
    case ViolationCause::kEstimateJump:
      return "estimate_jump";
  }
  return "unknown";
}

ConstraintAudit::ConstraintAudit(std::vector<RobotId> robots, std::vector<UavModel> models,
                                 double step_seconds)
    : robots_(std::move(robots)), models_(std::move(models)), step_seconds_(step_seconds) {
  if (robots_.size() != models_.size()) {
    throw InvalidArgument("ConstraintAudit: one model per robot expected");
  }
}

std::vector<Eigen::Vector2d> ConstraintAudit::arc(std::size_t uav, const UavPose& pose,
                                                  double roll) const {
  std::vector<Eigen::Vector2d> points{{pose.x, pose.y}};
  for (int s = 1; s <= kArcSamples; ++s) {
    const UavPose along = models_[uav].propagate(pose, roll, step_seconds_ * s / kArcSamples);
    points.emplace_back(along.x, along.y);
  }
  return points;
}

std::vector<double> ConstraintAudit::admissibleRolls(std::size_t uav, const UavPose& pose) const {
  const UavParameters& limits = models_[uav].parameters();
  const double low = std::max(-limits.bank_limit, pose.roll - limits.roll_rate_limit);
  const double high = std::min(limits.bank_limit, pose.roll + limits.roll_rate_limit);
  std::vector<double> rolls;
  for (int s = 0; s < kRollSweep; ++s) rolls.push_back(low + (high - low) * s / (kRollSweep - 1));
  return rolls;
}

bool ConstraintAudit::zonesMovedRecently(int step) const {
  return std::any_of(zone_moved_at_.begin(), zone_moved_at_.end(),
                     [&](const auto& entry) { return entry.second > step - kJumpMemory; });
}

std::vector<ViolationEvent> ConstraintAudit::audit(int step, const std::vector<UavPose>& poses,
                                                   const std::vector<double>& controls,
                                                   const SafeRegion& region) {
  if (poses.size() != robots_.size() || controls.size() != robots_.size()) {
    throw InvalidArgument("ConstraintAudit::audit: one pose and control per robot expected");
  }
  // Which zones moved out of their previous disc (or appeared) since the last audited step.
  for (const NoGoZone& zone : region.zones()) {
    const auto before = last_zones_.find(zone.feature);
    if (before == last_zones_.end() ? !last_zones_.empty()
                                    : (zone.centre - before->second.centre).norm() + zone.radius >
                                          before->second.radius + 1e-9) {
      zone_moved_at_[zone.feature] = step;
    }
    last_zones_[zone.feature] = zone;
  }
  const WorkingArea& area = region.area();
  auto clearOfZones = [&](const std::vector<Eigen::Vector2d>& points) {
    for (const NoGoZone& zone : region.zones()) {
      if (zone.contains(points.front())) continue;  // judged on its own
      for (const Eigen::Vector2d& point : points) {
        if (zone.contains(point)) return false;
      }
    }
    return true;
  };
  auto inArea = [&](const std::vector<Eigen::Vector2d>& points) {
    return std::all_of(points.begin(), points.end(),
                       [&](const Eigen::Vector2d& point) { return area.contains(point); });
  };

  std::vector<ViolationEvent> found;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const UavPose& pose = poses[i];
    const std::vector<Eigen::Vector2d> points = arc(i, pose, controls[i]);
    const bool started_in_area = area.contains(points.front());
    // The area.
    if (!inArea(points)) {
      double depth = 0.0;
      for (const Eigen::Vector2d& point : points)
        depth = std::max(depth, area.distanceOutside(point));
      ++counts_.area;
      found.push_back({step, robots_[i], std::nullopt, ViolationCause::kAvoidable, depth});
    }
    // Zones the step starts inside of: the cause that put the UAV there.
    for (const NoGoZone& zone : region.zones()) {
      const std::pair<std::size_t, TargetId> key{i, zone.feature};
      const double start_distance = (points.front() - zone.centre).norm();
      if (!zone.contains(points.front())) {
        inside_because_.erase(key);
        continue;
      }
      const auto known = inside_because_.find(key);
      const ViolationCause entered = step == 0 ? ViolationCause::kStartInside
                                     : known != inside_because_.end()
                                         ? known->second
                                         : ViolationCause::kEstimateJump;
      inside_because_[key] = entered;
      ViolationCause cause = entered;
      if ((points.back() - zone.centre).norm() < start_distance) {
        for (double roll : admissibleRolls(i, pose)) {
          const UavPose end = models_[i].propagate(pose, roll, step_seconds_);
          if ((Eigen::Vector2d(end.x, end.y) - zone.centre).norm() >= start_distance) {
            cause = ViolationCause::kAvoidable;
            break;
          }
        }
      }
      found.push_back({step, robots_[i], zone.feature, cause, zone.radius - start_distance});
    }
    // Zones entered during the step.
    double deepest = 0.0;
    std::optional<TargetId> deepest_zone;
    for (const NoGoZone& zone : region.zones()) {
      if (zone.contains(points.front())) continue;
      for (const Eigen::Vector2d& point : points) {
        const double depth = zone.radius - (point - zone.centre).norm();
        if (depth > deepest) {
          deepest = depth;
          deepest_zone = zone.feature;
        }
      }
    }
    if (deepest > 0.0) {
      bool avoidable = false;
      for (double roll : admissibleRolls(i, pose)) {
        const std::vector<Eigen::Vector2d> alternative = arc(i, pose, roll);
        if (clearOfZones(alternative) && (!started_in_area || inArea(alternative))) {
          avoidable = true;
          break;
        }
      }
      // At step 0 no earlier choice exists: an entry no roll avoids is the start's.
      const ViolationCause cause = avoidable                  ? ViolationCause::kAvoidable
                                   : step == 0                ? ViolationCause::kStartInside
                                   : zonesMovedRecently(step) ? ViolationCause::kEstimateJump
                                                              : ViolationCause::kAvoidable;
      found.push_back({step, robots_[i], deepest_zone, cause, deepest});
      // A step that ends inside a zone leaves the UAV there for this cause.
      for (const NoGoZone& zone : region.zones()) {
        if (!zone.contains(points.front()) && zone.contains(points.back())) {
          inside_because_[{i, zone.feature}] = cause;
        }
      }
    }
  }
  for (const ViolationEvent& event : found) {
    if (!event.target) continue;
    switch (event.cause) {
      case ViolationCause::kAvoidable:
        ++counts_.avoidable;
        break;
      case ViolationCause::kStartInside:
        ++counts_.start_inside;
        break;
      case ViolationCause::kEstimateJump:
        ++counts_.estimate_jump;
        break;
    }
  }
  if (!found.empty()) ++violating_steps_;
  events_.insert(events_.end(), found.begin(), found.end());
  return found;
}

}  // namespace igmpc
