#include "igmpc/planning/splam_prediction.h"

#include <array>

#include "igmpc/core/error.h"

namespace igmpc {

SplamPrediction::SplamPrediction(const EkfSlam& filter, const SlamBelief& belief,
                                 std::vector<UnicycleControl> options, SafeRegion safe_region,
                                 Objective objective, double step_seconds,
                                 SafetyLookahead safety)
    : filter_(filter),
      options_(std::move(options)),
      safe_region_(std::move(safe_region)),
      objective_(objective),
      step_seconds_(step_seconds),
      safety_(safety) {
  if (options_.empty()) throw InvalidArgument("SplamPrediction: no control options");
  if (!(step_seconds > 0.0)) throw InvalidArgument("SplamPrediction: step_seconds > 0");
  for (std::size_t k = 0; k < belief.features.size(); ++k) {
    features_.push_back(belief.feature(static_cast<int>(k)));
  }
  root_.pose = belief.pose();
  root_.covariance = belief.covariance;
}

bool SplamPrediction::expand(const Node& parent, std::span<const UnicycleControl> joint,
                             int hold_steps, Node* child) const {
  child->pose = parent.pose;
  child->covariance = parent.covariance;
  child->observations = parent.observations;
  const UnicycleControl& control = joint[0];
  for (int step = 0; step < hold_steps; ++step) {
    PlanarPose next = child->pose;
    if (!driveStep(control, &next)) return false;
    filter_.predictCovarianceInPlace(child->pose, control, step_seconds_, &child->covariance);
    child->pose = next;
    for (std::size_t k = 0; k < features_.size(); ++k) {
      if (!filter_.sensor().visible(next, features_[k])) continue;
      filter_.updateCovarianceInPlace(next, features_[k], static_cast<int>(k),
                                      &child->covariance);
      ++child->observations;
    }
  }
  return true;
}

bool SplamPrediction::driveStep(const UnicycleControl& control, PlanarPose* pose) const {
  const PlanarPose next = filter_.motion().propagate(*pose, control, step_seconds_);
  const std::array<Eigen::Vector2d, 2> segment{pose->head<2>(), next.head<2>()};
  if (!safe_region_.containsPath(segment)) return false;
  *pose = next;
  return true;
}

bool SplamPrediction::escapes(const PlanarPose& pose, int decisions_left) const {
  if (decisions_left == 0) return true;
  for (const UnicycleControl& control : options_) {
    PlanarPose next = pose;
    bool clear = true;
    for (int step = 0; step < safety_.hold_steps && clear; ++step) clear = driveStep(control, &next);
    if (clear && escapes(next, decisions_left - 1)) return true;
  }
  return false;
}

std::optional<SplamPrediction::Node> SplamPrediction::rollout(
    const std::vector<std::vector<UnicycleControl>>& controls) const {
  Node node = root_;
  Node next;
  for (const std::vector<UnicycleControl>& joint : controls) {
    if (!expand(node, joint, 1, &next)) return std::nullopt;
    std::swap(node, next);
  }
  return node;
}

}  // namespace igmpc
