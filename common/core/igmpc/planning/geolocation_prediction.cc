// SPDX-License-Identifier: Apache-2.0
#include "igmpc/planning/geolocation_prediction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "igmpc/core/angles.h"
#include "igmpc/core/error.h"
#include "igmpc/core/symmetric_eigen3.h"

namespace igmpc {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Own-tree nodes (summed over UAVs, times (1 + targets)) above which no tables are built.
constexpr double kMaxTableEntries = 4.0e6;
/// Decisions flown (or bounded) while building search tables between two looks at the clock:
/// one costs hold_steps arcs and field-of-view tests of every target, 1-10 us.
constexpr int kDecisionsPerClockCheck = 64;
/// Relative slack added to a bound that is not exact: covers the rounding of the eigenvalues
/// (closed form, within 1e-12 of exact) and of the accumulated sums, by a wide margin.
constexpr double kBoundSlack = 1e-9;
/// Relative distance from the extreme eigenvalue within which a target is on the plateau
/// (setPlateauTieBreak): equal priors give equal eigenvalues to within rounding.
constexpr double kPlateauTolerance = 1e-9;

Eigen::Vector2d headingDirection(double heading) { return {std::cos(heading), std::sin(heading)}; }

/// wrapAngle without std::remainder for the angles a step produces; the same value bit for bit
/// (x -+ 2 pi is exact there by Sterbenz's lemma, and it is the remainder IEEE defines).
double wrapStep(double angle) {
  constexpr double kTwoPi = 2.0 * kPi;
  if (angle > -kPi && angle <= kPi) return angle;
  if (angle > kPi && angle < 2.5 * kPi) return angle - kTwoPi;
  if (angle <= -kPi && angle > -2.5 * kPi) return angle + kTwoPi;
  return wrapAngle(angle);
}

/// cameraAxes(heading, roll) from cached cosines and sines (the same arithmetic).
Eigen::Matrix3d axesFrom(const Eigen::Vector2d& direction, double cos_roll, double sin_roll) {
  const double ch = direction.x(), sh = direction.y();
  Eigen::Matrix3d axes;
  axes << sin_roll * sh, -sin_roll * ch, -cos_roll,  // down
      -cos_roll * sh, cos_roll * ch, -sin_roll,      // left
      ch, sh, 0.0;                                   // forward
  return axes;
}

/// Largest eigenvalue and trace of H^T W H when the rows of H are orthogonal with squared norms
/// 1 / planar2 and 1 / range2 (always so for the bearing/elevation Jacobian): the nonzero
/// eigenvalues are those of D^1/2 W D^1/2 with D = diag(1 / planar2, 1 / range2).
std::pair<double, double> incrementSpectrum(const Eigen::Matrix2d& weight, double planar2,
                                            double range2) {
  const double m00 = weight(0, 0) / planar2;
  const double m11 = weight(1, 1) / range2;
  const double m01 = 0.5 * (weight(0, 1) + weight(1, 0)) / std::sqrt(planar2 * range2);
  const double half_difference = 0.5 * (m00 - m11);
  const double largest =
      0.5 * (m00 + m11) + std::sqrt(half_difference * half_difference + m01 * m01);
  return {largest, m00 + m11};
}

}  // namespace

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
  if (arc_samples < 1 || arc_samples > kMaxArcSamples) {
    throw InvalidArgument("GeolocationPrediction: arc_samples must be in [1, " +
                          std::to_string(kMaxArcSamples) + "], got " + std::to_string(arc_samples));
  }
  for (const PlanningUav& uav : uavs_) {
    if (uav.roll_options.empty()) throw InvalidArgument("GeolocationPrediction: no roll options");
  }
  for (const PlanningUav& uav : uavs_) {
    std::vector<Arc> arcs;
    for (double roll : uav.roll_options) arcs.push_back(makeArc(uav.model, roll));
    arcs_.push_back(std::move(arcs));
    // Every sub-point lies within the arc length of the step's start (chord <= arc).
    reach_.push_back(uav.model.parameters().speed * step_seconds_);
    const double bank = uav.model.parameters().bank_limit;
    const double rate = uav.model.parameters().roll_rate_limit;
    std::vector<std::array<std::vector<Arc>, 2>> roll_ins;
    for (double roll : uav.roll_options) {
      std::array<std::vector<Arc>, 2> sides;
      for (int side = 0; side < 2; ++side) {
        const double target = side == 0 ? bank : -bank;
        for (double now = roll; rate > 0.0 && uav.model.rollTowards(now, target) != target;) {
          now = uav.model.rollTowards(now, target);
          sides[side].push_back(makeArc(uav.model, now));
        }
      }
      roll_ins.push_back(std::move(sides));
    }
    roll_ins_.push_back(std::move(roll_ins));
    loiter_bulge_.push_back(makeArc(uav.model, bank).bulge);
  }
  root_.poses = std::move(poses);
  for (const UavPose& pose : root_.poses) {
    root_.heading_directions.push_back(headingDirection(pose.heading));
  }
  for (const TargetBelief& target : belief.targets()) {
    all_targets_.push_back(static_cast<int>(estimates_.size()));
    estimates_.push_back(target.estimate);
    root_.information.push_back(target.information);
    if (cachesEigenvalues()) root_.eigenvalues.push_back(symmetricEigenvalues3(target.information));
  }
}

GeolocationBelief GeolocationPrediction::rootBelief() const {
  std::vector<TargetBelief> targets(estimates_.size());
  for (std::size_t j = 0; j < targets.size(); ++j) {
    targets[j].id = TargetId(static_cast<int>(j));
    targets[j].estimate = estimates_[j];
    targets[j].information = root_.information[j];
  }
  return GeolocationBelief(std::move(targets));
}

void GeolocationPrediction::setPlateauTieBreak(bool enabled) {
  tie_break_targets_.clear();
  tie_break_ = false;
  if (!enabled) return;
  if (!hasPlateaus(objective_)) {
    throw InvalidArgument(
        "GeolocationPrediction::setPlateauTieBreak: min_eig or max_eig of information expected, "
        "got " +
        objective_.name());
  }
  tie_break_ = true;
  // The plateau: the targets whose extreme eigenvalue is the objective's value at the root.
  const double extreme = value(root_);
  for (int j = 0; j < targetCount(); ++j) {
    const double own = blockValue(root_, j);
    const bool on_plateau = objective_.measure() == Measure::kMinEigenvalue
                                ? own <= extreme + kPlateauTolerance * std::abs(extreme)
                                : own >= extreme - kPlateauTolerance * std::abs(extreme);
    if (on_plateau) tie_break_targets_.push_back(j);
  }
  // A plateau of one target is none: the objective moves with that target's block, and the
  // tie-break would only reorder the ties the next target makes.
  if (tie_break_targets_.size() < 2) {
    tie_break_targets_.clear();
    tie_break_ = false;
  }
}

void GeolocationPrediction::setLongTermReward(std::optional<double> discount) {
  reward_discount_.reset();
  reward_priorities_.clear();
  view_radii_.clear();
  if (!discount) return;
  if (!(*discount > 0.0 && *discount < 1.0)) {
    throw InvalidArgument(
        "GeolocationPrediction::setLongTermReward: discount must be in (0, 1), got " +
        std::to_string(*discount));
  }
  reward_discount_ = discount;
  // g_j = min_k m_k / m_j: the weakest targets 1, the others by how much better known they are.
  std::vector<double> smallest;
  for (const Eigen::Matrix3d& information : root_.information) {
    smallest.push_back(symmetricEigenvalues3(information)(0));
  }
  const double weakest =
      smallest.empty() ? 0.0 : *std::min_element(smallest.begin(), smallest.end());
  for (double own : smallest) {
    reward_priorities_.push_back(own <= weakest ? 1.0 : std::max(weakest, 0.0) / own);
  }
  // The ring round each target from which each UAV, banked at its widest roll option with the
  // target abeam, has it on its optical axis: radius h tan(widest roll).
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    double widest_roll = 0.0;
    for (double roll : uavs_[i].roll_options) widest_roll = std::max(widest_roll, std::abs(roll));
    const double cone = widest_roll + uavs_[i].camera.parameters().half_field_of_view;
    for (const Eigen::Vector3d& estimate : estimates_) {
      const double height = root_.poses[i].altitude - estimate.z();
      if (!(cone < 0.5 * kPi - 1e-6)) {
        view_radii_.push_back(kInfinity);  // the view can reach the horizon: seen from anywhere
      } else if (!(height > 0.0)) {
        view_radii_.push_back(-1.0);  // a camera looking down never sees level or above
      } else {
        view_radii_.push_back(height * std::tan(widest_roll));
      }
    }
  }
}

double GeolocationPrediction::longTermViewTerm(int uav, const UavPose& pose, int target) const {
  if (!reward_discount_) return 0.0;
  const double radius = view_radii_[static_cast<std::size_t>(uav) * estimates_.size() + target];
  if (radius < 0.0) return 0.0;
  if (!std::isfinite(radius)) return 1.0;
  const Eigen::Vector3d& estimate = estimates_[target];
  const double distance =
      std::abs(std::hypot(pose.x - estimate.x(), pose.y - estimate.y()) - radius);
  if (!(distance > 0.0)) return 1.0;
  return std::pow(*reward_discount_, distance / reach_[uav]);  // reach_: the step length
}

double GeolocationPrediction::longTermReward(const Node& node) const {
  if (!reward_discount_) return 0.0;
  // The same arithmetic, in the same order, as SearchTables::longTermRewardUpperBound.
  double total = 0.0;
  for (int j = 0; j < targetCount(); ++j) {
    double best = 0.0;
    for (int i = 0; i < robotCount(); ++i) {
      best = std::max(best, longTermViewTerm(i, node.poses[i], j));
    }
    total += reward_priorities_[j] * best;
  }
  return total;
}

double GeolocationPrediction::blockValue(const Node& node, int target) const {
  if (node.eigenvalues.size() == node.information.size()) {
    return objective_.measure() == Measure::kMinEigenvalue ? node.eigenvalues[target](0)
                                                           : node.eigenvalues[target](2);
  }
  return objective_.value(std::span<const Eigen::Matrix3d>(&node.information[target], 1));
}

double GeolocationPrediction::tieBreakScore(const Node& node) const {
  if (!tie_break_) return 0.0;
  double total = 0.0;
  for (int j : tie_break_targets_) total += std::log(blockValue(node, j));
  return total;
}

bool GeolocationPrediction::cachesEigenvalues() const {
  return objective_.measure() == Measure::kMinEigenvalue ||
         objective_.measure() == Measure::kMaxEigenvalue ||
         objective_.measure() == Measure::kLogDeterminant;
}

double GeolocationPrediction::value(const Node& node) const {
  const bool cached = node.eigenvalues.size() == node.information.size();
  if (cached && objective_.measure() == Measure::kMinEigenvalue) {
    // The same reduction as Objective::value over the same closed-form eigenvalues.
    double smallest = kInfinity;
    for (const Eigen::Vector3d& values : node.eigenvalues) smallest = std::min(smallest, values(0));
    return node.eigenvalues.empty() ? 0.0 : smallest;
  }
  if (cached && objective_.measure() == Measure::kMaxEigenvalue) {
    double largest = -kInfinity;
    for (const Eigen::Vector3d& values : node.eigenvalues) largest = std::max(largest, values(2));
    return node.eigenvalues.empty() ? 0.0 : largest;
  }
  return objective_.value(std::span<const Eigen::Matrix3d>(node.information));
}

GeolocationPrediction::Arc GeolocationPrediction::makeArc(const UavModel& model,
                                                          double roll) const {
  // integrateCoordinatedTurn from the origin at heading 0, sub-sample by sub-sample, with the
  // same dt for each as a propagation over step_seconds * s / arc_samples.
  Arc arc;
  arc.roll = roll;
  arc.cos_roll = std::cos(roll);
  arc.sin_roll = std::sin(roll);
  const double speed = model.parameters().speed;
  for (int s = 1; s <= arc_samples_; ++s) {
    double forward = 0.0, left = 0.0, swept = 0.0;
    integrateCoordinatedTurn(0.0, 0.0, 0.0, roll, speed, step_seconds_ * s / arc_samples_, &forward,
                             &left, &swept);
    arc.points[s - 1] = Eigen::Vector2d(forward, left);
    arc.swept = swept;
  }
  arc.cos_swept = std::cos(arc.swept);
  arc.sin_swept = std::sin(arc.swept);
  // Sagitta of a sub-arc of length l sweeping t: (l / t)(1 - cos(t / 2)) = (l / t) 2 sin^2(t / 4),
  // written so it stays exact as t -> 0 (straight flight: 0).
  const double sub_swept = std::abs(arc.swept) / arc_samples_;
  const double sub_length = speed * step_seconds_ / arc_samples_;
  if (sub_swept > 0.0) {
    const double quarter = std::sin(0.25 * sub_swept);
    arc.bulge = sub_length / sub_swept * 2.0 * quarter * quarter;
  }
  return arc;
}

const GeolocationPrediction::Arc& GeolocationPrediction::arcFor(int uav, double roll,
                                                                Arc* scratch) const {
  const std::vector<double>& options = uavs_[uav].roll_options;
  for (std::size_t c = 0; c < options.size(); ++c) {
    if (options[c] == roll) return arcs_[uav][c];
  }
  *scratch = makeArc(uavs_[uav].model, roll);
  return *scratch;
}

bool GeolocationPrediction::pathClear(int uav, std::span<const Eigen::Vector2d> points,
                                      double bulge, bool returning, InsideZoneRule inside) const {
  // WorkingArea::contains, inlined: the box is convex, so the vertices of the chords suffice, and
  // the arc stays within `bulge` of its chords: the sub-samples must be that far inside.
  const Eigen::Vector2d low = safe_region_.area().min_corner.array() + bulge;
  const Eigen::Vector2d high = safe_region_.area().max_corner.array() - bulge;
  // A returning UAV (outside the area, flying back) is held to the zones alone.
  const std::size_t area_checked = returning ? 0 : points.size();
  for (std::size_t i = 0; i < area_checked; ++i) {
    const Eigen::Vector2d& point = points[i];
    const double margin = i == 0 ? bulge : 0.0;  // the start is a pose already flown to
    if (!(point.x() >= low.x() - margin && point.y() >= low.y() - margin &&
          point.x() <= high.x() + margin && point.y() <= high.y() + margin)) {
      return false;
    }
  }
  const Eigen::Vector2d& start = points.front();
  const double reach = reach_[uav];
  for (const NoGoZone& zone : safe_region_.zones()) {
    const double far = zone.radius + bulge + reach + 1e-6 * (1.0 + zone.radius + reach);
    if ((start - zone.centre).squaredNorm() > far * far) continue;  // out of reach this step
    if (inside == InsideZoneRule::kNoDeeperAtEnd && zone.contains(start)) {
      // It may turn inside (a steady way out may lead out of the area), ending no deeper.
      if ((points.back() - zone.centre).squaredNorm() < (start - zone.centre).squaredNorm()) {
        return false;
      }
      continue;
    }
    const NoGoZone widened{zone.feature, zone.centre, zone.radius + bulge};
    if (widened.contains(start)) {
      // The zone grew over the UAV, or the UAV is within the arc's bulge of its edge: the path
      // must lead out of it (as SafeRegion::containsPath).
      double previous = (start - zone.centre).squaredNorm();
      for (std::size_t i = 1; i < points.size(); ++i) {
        const double distance = (points[i] - zone.centre).squaredNorm();
        if (!(distance > previous)) return false;
        previous = distance;
      }
      continue;
    }
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      if (widened.intersectsSegment(points[i], points[i + 1])) return false;
    }
  }
  return true;
}

bool GeolocationPrediction::flyStep(int uav, const Arc& arc, UavPose* pose,
                                    Eigen::Vector2d* direction, bool returning,
                                    InsideZoneRule inside) const {
  if (!uavs_[uav].model.admissible(*pose, arc.roll)) return false;
  std::array<Eigen::Vector2d, kMaxArcSamples + 1> points;
  const Eigen::Vector2d start(pose->x, pose->y);
  const double ch = direction->x(), sh = direction->y();
  points[0] = start;
  for (int s = 0; s < arc_samples_; ++s) {
    const Eigen::Vector2d& body = arc.points[s];
    points[s + 1] =
        start + Eigen::Vector2d(ch * body.x() - sh * body.y(), sh * body.x() + ch * body.y());
  }
  if (!pathClear(uav, std::span(points.data(), arc_samples_ + 1), arc.bulge, returning, inside)) {
    return false;
  }
  pose->x = points[arc_samples_].x();
  pose->y = points[arc_samples_].y();
  pose->heading = wrapStep(pose->heading + arc.swept);
  pose->roll = arc.roll;
  // Rotate the cached (cos, sin) by the swept angle rather than a sincos per step: it drifts
  // from (cos, sin)(heading) by about an ulp per step.
  *direction = Eigen::Vector2d(ch * arc.cos_swept - sh * arc.sin_swept,
                               sh * arc.cos_swept + ch * arc.sin_swept);
  return true;
}

template <typename Visit>
void GeolocationPrediction::observe(int uav, const UavPose& pose, const Eigen::Vector2d& direction,
                                    const Arc& arc, Visit&& visit) const {
  const BearingElevationCamera& camera = uavs_[uav].camera;
  const Eigen::Matrix3d axes = axesFrom(direction, arc.cos_roll, arc.sin_roll);
  const Eigen::Vector3d position = pose.position();
  const Eigen::Matrix2d& weight = camera.noiseInformation();
  for (std::size_t j = 0; j < estimates_.size(); ++j) {
    const Eigen::Vector3d line_of_sight = estimates_[j] - position;
    if (!camera.visible(axes, line_of_sight)) continue;
    // BearingElevationCamera::information without the measurement itself (no atan2).
    const Eigen::Vector3d s = axes * line_of_sight;
    const double planar2 = s(0) * s(0) + s(1) * s(1);
    const double planar = std::sqrt(planar2);
    const double range2 = planar2 + s(2) * s(2);
    Eigen::Matrix<double, 2, 3> ds;
    ds << -s(1) / planar2, s(0) / planar2, 0.0,  //
        -s(2) * s(0) / (planar * range2), -s(2) * s(1) / (planar * range2), planar / range2;
    const Eigen::Matrix<double, 2, 3> H = ds * axes;
    const Eigen::Matrix3d information = H.transpose() * weight * H;
    visit(static_cast<int>(j), information, planar2, range2);
  }
}

bool GeolocationPrediction::expand(const Node& parent, std::span<const double> joint,
                                   int hold_steps, Node* child) const {
  child->poses = parent.poses;
  child->information = parent.information;
  child->observations = parent.observations;
  child->eigenvalues.clear();
  if (parent.heading_directions.size() == parent.poses.size()) {
    child->heading_directions = parent.heading_directions;
  } else {
    child->heading_directions.resize(parent.poses.size());
    for (std::size_t i = 0; i < parent.poses.size(); ++i) {
      child->heading_directions[i] = headingDirection(parent.poses[i].heading);
    }
  }
  Arc scratch;
  for (int step = 0; step < hold_steps; ++step) {
    for (std::size_t i = 0; i < uavs_.size(); ++i) {
      const int uav = static_cast<int>(i);
      const Arc& arc = arcFor(uav, joint[i], &scratch);
      UavPose& pose = child->poses[i];
      Eigen::Vector2d& direction = child->heading_directions[i];
      if (!flyStep(uav, arc, &pose, &direction)) return false;
      observe(uav, pose, direction, arc,
              [&](int target, const Eigen::Matrix3d& information, double, double) {
                child->information[target] += information;
                ++child->observations;
              });
    }
  }
  return true;
}

double GeolocationPrediction::circleRadius(int uav, double roll) const {
  return uavs_[uav].model.parameters().speed / std::abs(uavs_[uav].model.turnRate(roll));
}

double GeolocationPrediction::loiterRadius(int uav) const {
  return circleRadius(uav, uavs_[uav].model.parameters().bank_limit);
}

bool GeolocationPrediction::circleClear(int uav, const UavPose& pose,
                                        const Eigen::Vector2d& direction, double roll,
                                        double bulge) const {
  // Turning left (roll > 0) the centre lies to the left of the heading, at the circle's radius.
  const double radius = circleRadius(uav, roll);
  const double margin = bulge + 1e-6 * (1.0 + radius);
  const Eigen::Vector2d left(-direction.y(), direction.x());
  const Eigen::Vector2d centre =
      Eigen::Vector2d(pose.x, pose.y) + (roll > 0.0 ? radius : -radius) * left;
  const WorkingArea& area = safe_region_.area();
  const double reach = radius + margin;
  if (!((centre.array() - reach >= area.min_corner.array()).all() &&
        (centre.array() + reach <= area.max_corner.array()).all())) {
    return false;
  }
  // The circle misses a zone's disc if the disc lies wholly outside it or wholly within it.
  for (const NoGoZone& zone : safe_region_.zones()) {
    const double distance = (centre - zone.centre).norm();
    const bool outside = distance >= radius + zone.radius + margin;
    const bool within = distance + zone.radius + margin <= radius;
    if (!outside && !within) return false;
  }
  return true;
}

std::optional<double> GeolocationPrediction::loiterRoll(int uav, const UavPose& pose,
                                                        const Eigen::Vector2d& direction) const {
  const UavModel& model = uavs_[uav].model;
  const UavParameters& parameters = model.parameters();
  const double bank = parameters.bank_limit;
  if (!(bank > 0.0)) return std::nullopt;  // a UAV that cannot turn has no loiter
  // The circle the UAV is on: holding its roll needs no roll-in (the fixed strategy's path).
  if (pose.roll != 0.0 && std::abs(pose.roll) <= bank + 1e-12) {
    Arc scratch;
    if (circleClear(uav, pose, direction, pose.roll, arcFor(uav, pose.roll, &scratch).bulge)) {
      return pose.roll;
    }
  }
  const std::vector<double>& options = uavs_[uav].roll_options;
  int option = -1;
  for (std::size_t c = 0; c < options.size() && option < 0; ++c) {
    if (options[c] == pose.roll) option = static_cast<int>(c);
  }
  for (int side = 0; side < 2; ++side) {
    const double target = side == 0 ? bank : -bank;
    UavPose next = pose;
    Eigen::Vector2d next_direction = direction;
    bool clear = true;
    if (option >= 0) {  // the roll-in arcs are precomputed for every option's roll
      for (const Arc& arc : roll_ins_[uav][option][side]) {
        if (!(clear = flyStep(uav, arc, &next, &next_direction))) break;
      }
    } else {
      const double rate = parameters.roll_rate_limit;
      while (clear && rate > 0.0 && model.rollTowards(next.roll, target) != target) {
        clear = flyStep(uav, makeArc(model, model.rollTowards(next.roll, target)), &next,
                        &next_direction);
      }
    }
    if (!clear || model.rollTowards(next.roll, target) != target) continue;
    if (circleClear(uav, next, next_direction, target, loiter_bulge_[uav])) return target;
  }
  return std::nullopt;
}

bool GeolocationPrediction::viable(const Node& node) const {
  const bool cached = node.heading_directions.size() == node.poses.size();
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    const Eigen::Vector2d direction =
        cached ? node.heading_directions[i] : headingDirection(node.poses[i].heading);
    if (!loiterRoll(static_cast<int>(i), node.poses[i], direction)) return false;
  }
  return true;
}

bool GeolocationPrediction::canObserveWithin(int steps) const {
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    const PlanningUav& uav = uavs_[i];
    double widest_roll = 0.0;  // observations are made after a step, at an option's roll
    for (double roll : uav.roll_options) widest_roll = std::max(widest_roll, std::abs(roll));
    const double cone = widest_roll + uav.camera.parameters().half_field_of_view;
    if (!(cone < 0.5 * kPi - 1e-6)) return true;  // the view can reach the horizon
    const double reach = uav.model.parameters().speed * step_seconds_ * steps;
    const UavPose& pose = root_.poses[i];
    for (const Eigen::Vector3d& estimate : estimates_) {
      const double height = pose.altitude - estimate.z();
      if (!(height > 0.0)) continue;  // a camera looking down never sees level or above
      const double footprint = height * std::tan(cone);
      const double distance = std::hypot(estimate.x() - pose.x, estimate.y() - pose.y);
      if (distance <= (reach + footprint) * (1.0 + 1e-6) + 1e-6) return true;
    }
  }
  return false;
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

GeolocationPrediction::SearchTables GeolocationPrediction::searchTables(
    int decisions, int hold_steps, const Deadline& deadline) const {
  if (decisions < 1 || hold_steps < 1) {
    throw InvalidArgument("GeolocationPrediction::searchTables: decisions and hold_steps >= 1");
  }
  const int targets = targetCount();
  double entries = 0.0;
  for (const PlanningUav& uav : uavs_) {
    double level = 1.0;
    for (int depth = 0; depth <= decisions; ++depth) {
      // The reward's terms, if any, take one number per node and target more.
      entries += level * (1.0 + targets * (reward_discount_ ? 2.0 : 1.0));
      level *= static_cast<double>(uav.roll_options.size());
    }
  }
  SearchTables tables;
  if (entries > kMaxTableEntries) return tables;  // invalid: expand node by node
  int decisions_flown = 0;
  // True once the deadline has passed (the tables are then left invalid); looks at the first
  // decision and every kDecisionsPerClockCheck after it.
  auto outOfTime = [&] {
    return decisions_flown++ % kDecisionsPerClockCheck == 0 && deadline.passed();
  };

  tables.decisions_ = decisions;
  tables.hold_steps_ = hold_steps;
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    const int uav = static_cast<int>(i);
    SearchTables::RobotTree tree;
    tree.option_count = static_cast<int>(uavs_[i].roll_options.size());
    int level_size = 1;
    int total = 0;
    for (int depth = 0; depth <= decisions; ++depth) {
      tree.level_offsets.push_back(total);
      total += level_size;
      level_size *= tree.option_count;
    }
    tree.edges.resize(total);
    tree.edges[0].feasible = true;
    tree.edges[0].pose = root_.poses[i];
    tree.edges[0].heading_direction = root_.heading_directions[i];
    // Fly every decision of the own tree, level by level.
    std::vector<std::pair<double, double>> spectra;  // per increment: (largest, trace)
    for (int depth = 0; depth < decisions; ++depth) {
      const int parents = tree.level_offsets[depth + 1] - tree.level_offsets[depth];
      for (int s = 0; s < parents; ++s) {
        const SearchTables::Edge& from = tree.edges[tree.level_offsets[depth] + s];
        for (int c = 0; c < tree.option_count; ++c) {
          if (outOfTime()) return SearchTables();
          SearchTables::Edge& edge =
              tree.edges[tree.level_offsets[depth + 1] + s * tree.option_count + c];
          edge.first_increment = static_cast<int>(tree.increments.size());
          if (!from.feasible) continue;
          const Arc& arc = arcs_[i][c];
          UavPose pose = from.pose;
          Eigen::Vector2d direction = from.heading_direction;
          bool feasible = true;
          for (int step = 0; step < hold_steps && feasible; ++step) {
            feasible = flyStep(uav, arc, &pose, &direction);
            if (!feasible) break;
            observe(
                uav, pose, direction, arc,
                [&](int target, const Eigen::Matrix3d& information, double planar2, double range2) {
                  tree.increments.push_back({step, target, information});
                  spectra.push_back(
                      incrementSpectrum(uavs_[i].camera.noiseInformation(), planar2, range2));
                });
          }
          if (!feasible) {
            tree.increments.resize(edge.first_increment);
            spectra.resize(edge.first_increment);
            continue;
          }
          edge.feasible = true;
          edge.pose = pose;
          edge.heading_direction = direction;
          edge.increment_count = static_cast<int>(tree.increments.size()) - edge.first_increment;
        }
      }
    }
    // The most any continuation adds, from the leaves up.
    const int width = 2 * targets;
    tree.alive.assign(total, 0);
    tree.gains.assign(static_cast<std::size_t>(total) * width, -kInfinity);
    for (int s = tree.level_offsets[decisions]; s < total; ++s) {
      if (!tree.edges[s].feasible) continue;
      tree.alive[s] = 1;
      std::fill_n(tree.gains.begin() + static_cast<std::ptrdiff_t>(s) * width, width, 0.0);
    }
    std::vector<double> edge_gain(width);
    for (int depth = decisions - 1; depth >= 0; --depth) {
      const int parents = tree.level_offsets[depth + 1] - tree.level_offsets[depth];
      for (int s = 0; s < parents; ++s) {
        if (outOfTime()) return SearchTables();
        const int node = tree.level_offsets[depth] + s;
        double* gains = tree.gains.data() + static_cast<std::ptrdiff_t>(node) * width;
        for (int c = 0; c < tree.option_count; ++c) {
          const int next = tree.level_offsets[depth + 1] + s * tree.option_count + c;
          if (!tree.alive[next]) continue;
          tree.alive[node] = 1;
          const SearchTables::Edge& edge = tree.edges[next];
          std::fill(edge_gain.begin(), edge_gain.end(), 0.0);
          for (int k = edge.first_increment; k < edge.first_increment + edge.increment_count; ++k) {
            const int target = tree.increments[k].target;
            edge_gain[2 * target] += spectra[k].first;
            edge_gain[2 * target + 1] += spectra[k].second;
          }
          const double* below = tree.gains.data() + static_cast<std::ptrdiff_t>(next) * width;
          for (int e = 0; e < width; ++e) gains[e] = std::max(gains[e], edge_gain[e] + below[e]);
        }
      }
    }
    if (reward_discount_) {
      // The largest view term of any full-depth leaf below each node, from the leaves up.
      tree.reward_terms.assign(static_cast<std::size_t>(total) * targets, 0.0);
      for (int s = tree.level_offsets[decisions]; s < total; ++s) {
        if (!tree.alive[s]) continue;
        for (int j = 0; j < targets; ++j) {
          tree.reward_terms[static_cast<std::size_t>(s) * targets + j] =
              longTermViewTerm(uav, tree.edges[s].pose, j);
        }
      }
      for (int depth = decisions - 1; depth >= 0; --depth) {
        const int parents = tree.level_offsets[depth + 1] - tree.level_offsets[depth];
        for (int s = 0; s < parents; ++s) {
          const int node = tree.level_offsets[depth] + s;
          double* terms = tree.reward_terms.data() + static_cast<std::ptrdiff_t>(node) * targets;
          for (int c = 0; c < tree.option_count; ++c) {
            const int next = tree.level_offsets[depth + 1] + s * tree.option_count + c;
            if (!tree.alive[next]) continue;
            const double* below =
                tree.reward_terms.data() + static_cast<std::ptrdiff_t>(next) * targets;
            for (int j = 0; j < targets; ++j) terms[j] = std::max(terms[j], below[j]);
          }
        }
      }
    }
    tables.robots_.push_back(std::move(tree));
  }
  tables.problem_ = this;
  return tables;
}

bool GeolocationPrediction::SearchTables::expand(const Node& parent, int depth,
                                                 std::span<const int> sequences,
                                                 Node* child) const {
  const std::size_t uavs = robots_.size();
  std::array<const Edge*, 64> edges_small;
  std::vector<const Edge*> edges_large;
  const Edge** edges = edges_small.data();
  if (uavs > edges_small.size()) {
    edges_large.resize(uavs);
    edges = edges_large.data();
  }
  for (std::size_t i = 0; i < uavs; ++i) {
    const RobotTree& tree = robots_[i];
    edges[i] = &tree.edges[tree.level_offsets[depth + 1] + sequences[i]];
    if (!edges[i]->feasible) return false;
  }
  child->poses.resize(uavs);
  child->heading_directions.resize(uavs);
  for (std::size_t i = 0; i < uavs; ++i) {
    child->poses[i] = edges[i]->pose;
    child->heading_directions[i] = edges[i]->heading_direction;
  }
  child->information = parent.information;
  child->observations = parent.observations;
  const bool cache = problem_->cachesEigenvalues();
  if (cache) child->eigenvalues = parent.eigenvalues;
  // Add in the order expand() does: step by step, UAV by UAV, target by target.
  bool changed = false;
  for (int step = 0; step < hold_steps_; ++step) {
    for (std::size_t i = 0; i < uavs; ++i) {
      const Edge& edge = *edges[i];
      const Increment* increment = robots_[i].increments.data() + edge.first_increment;
      const Increment* end = increment + edge.increment_count;
      for (; increment != end; ++increment) {
        if (increment->step != step) continue;
        child->information[increment->target] += increment->information;
        ++child->observations;
        if (cache)
          child->eigenvalues[increment->target](0) = std::numeric_limits<double>::quiet_NaN();
        changed = true;
      }
    }
  }
  if (cache && changed) {
    for (std::size_t j = 0; j < child->eigenvalues.size(); ++j) {
      if (std::isnan(child->eigenvalues[j](0))) {
        child->eigenvalues[j] = symmetricEigenvalues3(child->information[j]);
      }
    }
  }
  return true;
}

double GeolocationPrediction::SearchTables::upperBound(const Node& node, int depth,
                                                       std::span<const int> sequences) const {
  return boundOf(problem_->objective_, problem_->all_targets_, node, depth, sequences);
}

double GeolocationPrediction::SearchTables::tieBreakUpperBound(
    const Node& node, int depth, std::span<const int> sequences) const {
  if (!problem_->tie_break_) return 0.0;
  // log is monotone, and so is a rounded sum: the per-target bounds bound the sum of the logs.
  double total = 0.0;
  for (int j : problem_->tie_break_targets_) {
    const int block[] = {j};
    const double bound = boundOf(problem_->objective_, block, node, depth, sequences);
    if (bound == -kInfinity) return -kInfinity;  // no full-depth leaf below
    if (!(bound > 0.0)) return kInfinity;        // no finite bound: no pruning
    total += std::log(bound);
  }
  return total;
}

double GeolocationPrediction::SearchTables::longTermRewardUpperBound(
    const Node& /*node*/, int depth, std::span<const int> sequences) const {
  // The bound depends on the UAVs' own subtrees alone, not on the information.
  if (!problem_->reward_discount_) return 0.0;
  const std::size_t uavs = robots_.size();
  const int targets = problem_->targetCount();
  std::array<const double*, 64> terms_small;
  std::vector<const double*> terms_large;
  const double** terms = terms_small.data();
  if (uavs > terms_small.size()) {
    terms_large.resize(uavs);
    terms = terms_large.data();
  }
  for (std::size_t i = 0; i < uavs; ++i) {
    const RobotTree& tree = robots_[i];
    if (tree.reward_terms.empty()) return kInfinity;  // built before the reward was set
    const int index = tree.level_offsets[depth] + sequences[i];
    if (!tree.alive[index]) return -kInfinity;  // this UAV cannot complete the horizon
    terms[i] = tree.reward_terms.data() + static_cast<std::ptrdiff_t>(index) * targets;
  }
  // longTermReward's arithmetic over the largest terms: each sum and max is monotone in its
  // arguments, so this is at least the reward of every leaf below, and equal at full depth.
  double total = 0.0;
  for (int j = 0; j < targets; ++j) {
    double best = 0.0;
    for (std::size_t i = 0; i < uavs; ++i) best = std::max(best, terms[i][j]);
    total += problem_->reward_priorities_[j] * best;
  }
  return total;
}

double GeolocationPrediction::SearchTables::boundOf(const Objective& objective,
                                                    std::span<const int> blocks, const Node& node,
                                                    int depth,
                                                    std::span<const int> sequences) const {
  if (objective.kind() != MatrixKind::kInformation) return kInfinity;  // no bound: no pruning
  const std::size_t uavs = robots_.size();
  const int targets = static_cast<int>(node.information.size());
  const int width = 2 * targets;
  std::array<const double*, 64> gains_small;
  std::vector<const double*> gains_large;
  const double** gains = gains_small.data();
  if (uavs > gains_small.size()) {
    gains_large.resize(uavs);
    gains = gains_large.data();
  }
  for (std::size_t i = 0; i < uavs; ++i) {
    const RobotTree& tree = robots_[i];
    const int index = tree.level_offsets[depth] + sequences[i];
    if (!tree.alive[index]) return -kInfinity;  // this UAV cannot complete the horizon
    gains[i] = tree.gains.data() + static_cast<std::ptrdiff_t>(index) * width;
  }
  auto gainOf = [&](int target, int kind) {
    double total = 0.0;
    for (std::size_t i = 0; i < uavs; ++i) total += gains[i][2 * target + kind];
    return total;
  };
  const bool cached = node.eigenvalues.size() == node.information.size();
  auto eigenvaluesOf = [&](int target) {
    return cached ? node.eigenvalues[target] : symmetricEigenvalues3(node.information[target]);
  };
  switch (objective.measure()) {
    case Measure::kMinEigenvalue: {
      if (blocks.empty()) return 0.0;
      double bound = kInfinity;
      for (int j : blocks) {
        const Eigen::Vector3d values = eigenvaluesOf(j);
        const double largest = gainOf(j, 0);
        const double trace = gainOf(j, 1);
        if (largest == 0.0 && trace == 0.0) {
          bound = std::min(bound, values(0));  // nothing can change this block: exact
          continue;
        }
        const double block_trace = node.information[j].trace();
        const double term = std::min({values(0) + largest, 0.5 * (values(0) + values(1) + trace),
                                      (block_trace + trace) / 3.0});
        bound = std::min(bound, term + kBoundSlack * (std::abs(block_trace) + trace));
      }
      return bound;
    }
    case Measure::kMaxEigenvalue: {
      if (blocks.empty()) return 0.0;
      double bound = -kInfinity;
      for (int j : blocks) {
        const Eigen::Vector3d values = eigenvaluesOf(j);
        const double largest = gainOf(j, 0);
        double term = values(2) + largest;
        if (largest != 0.0) {
          term += kBoundSlack * (std::abs(node.information[j].trace()) + gainOf(j, 1));
        }
        bound = std::max(bound, term);
      }
      return bound;
    }
    case Measure::kTrace:
    case Measure::kTracePerRow: {
      // The same sum as Objective::value when nothing is added, so ties stay exact.
      double total = 0.0;
      double added = 0.0;
      double magnitude = 0.0;
      for (int j : blocks) {
        const double block_trace = node.information[j].trace();
        const double trace = gainOf(j, 1);
        total += block_trace + trace;
        added += trace;
        magnitude += std::abs(block_trace) + trace;
      }
      if (added != 0.0) total += kBoundSlack * magnitude;
      if (objective.measure() == Measure::kTracePerRow) {
        return blocks.empty() ? 0.0 : total / (3.0 * static_cast<double>(blocks.size()));
      }
      return total;
    }
    case Measure::kLogDeterminant: {
      // A + D <= A + L I in the Loewner order, and log det is monotone. The objective factors
      // with LDLT, not eigenvalues, so the bound always carries slack.
      double total = 0.0;
      for (int j : blocks) {
        const Eigen::Vector3d values = eigenvaluesOf(j);
        const double largest = gainOf(j, 0);
        for (int k = 0; k < 3; ++k) {
          const double shifted = values(k) + largest;
          if (!(shifted > 0.0)) return kInfinity;
          total += std::log(shifted);
        }
      }
      return total + kBoundSlack * (1.0 + std::abs(total)) + 1e-9;
    }
  }
  return kInfinity;
}

}  // namespace igmpc
