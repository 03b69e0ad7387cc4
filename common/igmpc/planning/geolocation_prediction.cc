#include "igmpc/planning/geolocation_prediction.h"

#include <array>

#include "igmpc/core/error.h"
#include "igmpc/estimation/information_filter.h"

namespace igmpc {

GeolocationPrediction::GeolocationPrediction(std::vector<PlanningUav> uavs,
                                             std::vector<UavPose> poses,
                                             const GeolocationBelief& belief,
                                             SafeRegion safe_region, Objective objective,
                                             double step_seconds, int arc_samples,
                                             SafetyLookahead safety)
    : uavs_(std::move(uavs)),
      safe_region_(std::move(safe_region)),
      objective_(objective),
      step_seconds_(step_seconds),
      arc_samples_(arc_samples),
      safety_(safety) {
  if (poses.size() != uavs_.size()) {
    throw InvalidArgument("GeolocationPrediction: one pose per UAV expected");
  }
  if (!(step_seconds > 0.0)) throw InvalidArgument("GeolocationPrediction: step_seconds > 0");
  if (arc_samples < 1 || arc_samples > 64) {
    throw InvalidArgument("GeolocationPrediction: arc_samples must be in [1, 64]");
  }
  for (const PlanningUav& uav : uavs_) {
    if (uav.roll_options.empty()) throw InvalidArgument("GeolocationPrediction: no roll options");
  }
  root_.poses = std::move(poses);
  for (const TargetBelief& target : belief.targets()) {
    estimates_.push_back(target.estimate);
    root_.information.push_back(target.information);
  }
}

bool GeolocationPrediction::flyStep(const PlanningUav& uav, double roll, UavPose* pose) const {
  if (!uav.model.admissible(*pose, roll)) return false;
  std::array<Eigen::Vector2d, 65> arc;
  arc[0] = Eigen::Vector2d(pose->x, pose->y);
  UavPose sample;
  for (int s = 1; s <= arc_samples_; ++s) {
    sample = uav.model.propagate(*pose, roll, step_seconds_ * s / arc_samples_);
    arc[s] = Eigen::Vector2d(sample.x, sample.y);
  }
  if (!safe_region_.containsPath(std::span(arc.data(), arc_samples_ + 1))) return false;
  *pose = sample;
  return true;
}

bool GeolocationPrediction::expand(const Node& parent, std::span<const double> joint,
                                   int hold_steps, Node* child) const {
  child->poses = parent.poses;
  child->information = parent.information;
  child->observations = parent.observations;
  for (int step = 0; step < hold_steps; ++step) {
    for (std::size_t i = 0; i < uavs_.size(); ++i) {
      const PlanningUav& uav = uavs_[i];
      UavPose& pose = child->poses[i];
      if (!flyStep(uav, joint[i], &pose)) return false;
      const Eigen::Matrix3d axes = cameraAxes(pose.heading, pose.roll);
      const Eigen::Vector3d position = pose.position();
      for (std::size_t j = 0; j < estimates_.size(); ++j) {
        const Eigen::Vector3d line_of_sight = estimates_[j] - position;
        if (!uav.camera.visible(axes, line_of_sight)) continue;
        child->information[j] += uav.camera.information(axes, line_of_sight);
        ++child->observations;
      }
    }
  }
  return true;
}

bool GeolocationPrediction::escapes(const PlanningUav& uav, const UavPose& pose,
                                    int decisions_left) const {
  if (decisions_left == 0) return true;
  for (double roll : uav.roll_options) {
    UavPose next = pose;
    bool clear = true;
    for (int step = 0; step < safety_.hold_steps && clear; ++step) {
      clear = flyStep(uav, roll, &next);
    }
    if (clear && escapes(uav, next, decisions_left - 1)) return true;
  }
  return false;
}

bool GeolocationPrediction::viable(const Node& node) const {
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    if (!escapes(uavs_[i], node.poses[i], safety_.decisions)) return false;
  }
  return true;
}

std::optional<GeolocationPrediction::Node> GeolocationPrediction::rollout(
    const std::vector<std::vector<double>>& controls) const {
  Node node = root_;
  Node next;
  for (const std::vector<double>& joint : controls) {
    if (joint.size() != uavs_.size()) {
      throw InvalidArgument("GeolocationPrediction::rollout: one control per UAV expected");
    }
    if (!expand(node, joint, 1, &next)) return std::nullopt;
    std::swap(node, next);
  }
  return node;
}

}  // namespace igmpc
