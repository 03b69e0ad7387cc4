#include "igmpc/planning/geolocation_prediction.h"

#include <array>

#include "igmpc/core/error.h"
#include "igmpc/estimation/information_filter.h"

namespace igmpc {

GeolocationPrediction::GeolocationPrediction(std::vector<PlanningUav> uavs,
                                             std::vector<UavPose> poses,
                                             const GeolocationBelief& belief,
                                             SafeRegion safe_region, Objective objective,
                                             double step_seconds, int arc_samples)
    : uavs_(std::move(uavs)),
      safe_region_(std::move(safe_region)),
      objective_(objective),
      step_seconds_(step_seconds),
      arc_samples_(arc_samples) {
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

bool GeolocationPrediction::expand(const Node& parent, std::span<const double> joint,
                                   int hold_steps, Node* child) const {
  child->poses = parent.poses;
  child->information = parent.information;
  child->observations = parent.observations;
  std::array<Eigen::Vector2d, 65> arc;
  for (int step = 0; step < hold_steps; ++step) {
    for (std::size_t i = 0; i < uavs_.size(); ++i) {
      const PlanningUav& uav = uavs_[i];
      UavPose& pose = child->poses[i];
      if (!uav.model.admissible(pose, joint[i])) return false;
      arc[0] = Eigen::Vector2d(pose.x, pose.y);
      for (int s = 1; s <= arc_samples_; ++s) {
        const UavPose sample =
            uav.model.propagate(pose, joint[i], step_seconds_ * s / arc_samples_);
        arc[s] = Eigen::Vector2d(sample.x, sample.y);
      }
      if (!safe_region_.containsPath(std::span(arc.data(), arc_samples_ + 1))) return false;
      pose = uav.model.propagate(pose, joint[i], step_seconds_);
      for (std::size_t j = 0; j < estimates_.size(); ++j) {
        if (!uav.camera.visible(pose, estimates_[j])) continue;
        child->information[j] +=
            InformationFilter::predictedInformation(uav.camera, pose, estimates_[j]);
        ++child->observations;
      }
    }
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
