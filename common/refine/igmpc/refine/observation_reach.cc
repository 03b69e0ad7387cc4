// SPDX-License-Identifier: Apache-2.0
#include "igmpc/refine/observation_reach.h"

#include <cmath>

#include "igmpc/core/angles.h"
#include "igmpc/core/error.h"
#include "igmpc/core/symmetric_eigen3.h"

namespace igmpc {
namespace {

/// Relative and absolute slack in favour of "may observe", far above the round-off of the
/// distances and tangents compared.
constexpr double kRelativeSlack = 1e-9;
constexpr double kAbsoluteSlack = 1e-9;

}  // namespace

bool mayObserve(const GeolocationPrediction& problem, int robot, int target, int steps) {
  if (robot < 0 || robot >= problem.robotCount() || target < 0 || target >= problem.targetCount() ||
      steps < 0) {
    throw InvalidArgument("mayObserve: robot, target or steps out of range");
  }
  const PlanningUav& uav = problem.uavs()[robot];
  const UavPose& root = problem.root().poses[robot];
  const Eigen::Vector3d& estimate = problem.estimates()[target];
  // Largest angle from nadir at which the camera sees anything: bank limit plus half the view.
  const double cone =
      uav.model.parameters().bank_limit + uav.camera.parameters().half_field_of_view;
  if (!(cone < 0.5 * kPi - 1e-6)) return true;  // the view can reach the horizon
  const double height = root.altitude - estimate.z();
  if (!(height > 0.0)) return false;  // level or above: outside a cone that opens downwards
  const double footprint = height * std::tan(cone) * (1.0 + kRelativeSlack) + kAbsoluteSlack;
  const Eigen::Vector2d start(root.x, root.y);
  const Eigen::Vector2d seen = estimate.head<2>();
  const double reach = uav.model.parameters().speed * problem.stepSeconds() * steps;
  if ((seen - start).norm() > (reach + footprint) * (1.0 + kRelativeSlack) + kAbsoluteSlack) {
    return false;
  }
  for (const NoGoZone& zone : problem.safeRegion().zones()) {
    // Farthest a point of the footprint disc gets from the zone's centre.
    const double farthest = (seen - zone.centre).norm() + footprint;
    if (!(farthest * (1.0 + kRelativeSlack) + kAbsoluteSlack < zone.radius)) continue;
    // The disc lies inside the zone. Outside it at the root, the UAV never enters it; inside,
    // it only moves away from the centre.
    if (!zone.contains(start)) return false;
    if (farthest * (1.0 + kRelativeSlack) + kAbsoluteSlack <= (start - zone.centre).norm()) {
      return false;
    }
  }
  return true;
}

bool noPlanCanExceed(const GeolocationPrediction& problem, int steps, double score) {
  const Objective& objective = problem.objective();
  if (objective.measure() != Measure::kMinEigenvalue ||
      objective.kind() != MatrixKind::kInformation) {
    return false;
  }
  for (int j = 0; j < problem.targetCount(); ++j) {
    // The same closed form the objective applies to a block no observation changed.
    const double prior = symmetricEigenvalues3(problem.root().information[j])(0);
    if (!(objective.score(prior) <= score)) continue;
    bool observable = false;
    for (int i = 0; i < problem.robotCount() && !observable; ++i) {
      observable = mayObserve(problem, i, j, steps);
    }
    if (!observable) return true;
  }
  return false;
}

}  // namespace igmpc
