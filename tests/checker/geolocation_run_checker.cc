// SPDX-License-Identifier: Apache-2.0
#include "geolocation_run_checker.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace igmpc::check {
namespace {

constexpr double kGravity = 9.80665;
constexpr double kPi = 3.14159265358979323846;
constexpr int kArcSamples = 64;  ///< Points per step checked against the area and zones.
constexpr int kRollSweep = 41;   ///< Admissible rolls tried when judging avoidability.
constexpr int kJumpMemory = 8;   ///< Steps a moved zone counts as the cause of an entry.
constexpr std::size_t kMaxFindings = 20;
constexpr double kPositionTolerance = 1e-6;  ///< [m]
constexpr double kAngleTolerance = 1e-9;     ///< [rad]
/// sqrt of the chi-square 95% quantile with 2 degrees of freedom: -2 ln(0.05).
const double kConfidenceScale = std::sqrt(-2.0 * std::log(0.05));

double wrap(double angle) {
  angle = std::fmod(angle + kPi, 2.0 * kPi);
  if (angle < 0.0) angle += 2.0 * kPi;
  return angle - kPi;
}

struct Pose {
  double x = 0.0, y = 0.0, altitude = 0.0, heading = 0.0, roll = 0.0;
  Eigen::Vector2d planar() const { return {x, y}; }
  Eigen::Vector3d position() const { return {x, y, altitude}; }
};

/// The pose `fraction` of a step after `start` under a constant roll: the exact circle of a
/// coordinated turn at constant speed (heading rate g tan(roll) / V).
Pose flown(const Pose& start, double roll, double speed, double seconds) {
  const double rate = kGravity * std::tan(roll) / speed;
  const double swept = rate * seconds;
  Pose end = start;
  end.roll = roll;
  end.heading = start.heading + swept;
  const double half = 0.5 * swept;
  const double sinc = std::abs(half) < 1e-7 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
  const double chord = speed * seconds * sinc;
  end.x = start.x + chord * std::cos(start.heading + half);
  end.y = start.y + chord * std::sin(start.heading + half);
  return end;
}

std::vector<Eigen::Vector2d> arcPoints(const Pose& start, double roll, const UavSpec& uav,
                                       double step_seconds) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(kArcSamples + 1);
  for (int s = 0; s <= kArcSamples; ++s) {
    points.push_back(flown(start, roll, uav.speed, step_seconds * s / kArcSamples).planar());
  }
  return points;
}

/// Camera axes (down, left, forward) of a belly camera: the level body axes rolled about the
/// forward axis, left wing down for a positive roll.
struct Axes {
  Eigen::Vector3d down, left, forward;
};

Axes cameraAxes(double heading, double roll) {
  const Eigen::Vector3d forward(std::cos(heading), std::sin(heading), 0.0);
  const Eigen::Vector3d level_left(-std::sin(heading), std::cos(heading), 0.0);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::AngleAxisd rolled(-roll, forward);
  return {rolled * (-up), rolled * level_left, forward};
}

Eigen::Vector2d measure(const Axes& axes, const Eigen::Vector3d& line_of_sight) {
  const double a = axes.down.dot(line_of_sight);
  const double b = axes.left.dot(line_of_sight);
  const double c = axes.forward.dot(line_of_sight);
  return {std::atan2(b, a), std::atan2(c, std::hypot(a, b))};
}

/// d measurement / d target by central differences.
Eigen::Matrix<double, 2, 3> jacobian(const Axes& axes, const Eigen::Vector3d& line_of_sight) {
  constexpr double kStep = 1e-2;  // [m]; the ranges are hundreds of metres
  Eigen::Matrix<double, 2, 3> H;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d delta = Eigen::Vector3d::Zero();
    delta(axis) = kStep;
    Eigen::Vector2d difference =
        measure(axes, line_of_sight + delta) - measure(axes, line_of_sight - delta);
    difference(0) = wrap(difference(0));
    H.col(axis) = difference / (2.0 * kStep);
  }
  return H;
}

double angleFromAxis(const Axes& axes, const Eigen::Vector3d& line_of_sight) {
  const double cosine = axes.down.dot(line_of_sight) / line_of_sight.norm();
  return std::acos(std::clamp(cosine, -1.0, 1.0));
}

struct Zone {
  Eigen::Vector2d centre;
  double radius = 0.0;
};

struct TargetState {
  Eigen::Vector3d estimate;
  Eigen::Matrix3d information;
};

Zone zoneOf(const TargetState& target, double safety) {
  const Eigen::Matrix3d covariance = target.information.inverse();
  const Eigen::Matrix2d horizontal = covariance.topLeftCorner<2, 2>();
  const double largest =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(horizontal, Eigen::EigenvaluesOnly)
          .eigenvalues()
          .maxCoeff();
  return {target.estimate.head<2>(), kConfidenceScale * std::sqrt(std::max(largest, 0.0)) + safety};
}

/// Reads the numbers of a JSON array, counting the non-finite ones (written as strings).
std::vector<double> numbers(const nlohmann::json& array, int* non_finite) {
  std::vector<double> values;
  for (const nlohmann::json& value : array) {
    if (value.is_number()) {
      values.push_back(value.get<double>());
      if (!std::isfinite(values.back())) ++*non_finite;
    } else if (value.is_string()) {
      ++*non_finite;
      values.push_back(std::nan(""));
    } else {
      throw std::runtime_error("run checker: a number was expected, got " + value.dump());
    }
  }
  return values;
}

class RunCheck {
 public:
  RunCheck(const nlohmann::json& run, const MissionSpec& spec) : run_(run), spec_(spec) {}

  Verdict check() {
    read();
    replayBelief();
    for (int k = 0; k < verdict_.steps; ++k) {
      for (std::size_t i = 0; i < spec_.uavs.size(); ++i) checkStep(k, i);
    }
    checkFieldOfView();
    return verdict_;
  }

 private:
  void note(int step, int robot, const std::string& what) {
    if (verdict_.findings.size() < kMaxFindings) verdict_.findings.push_back({step, robot, what});
  }

  void read() {
    if (run_.at("mission").get<std::string>() != "geolocation") {
      throw std::runtime_error("run checker: not a geolocation record");
    }
    verdict_.steps = run_.at("steps").get<int>();
    const int steps = verdict_.steps;
    const nlohmann::json& robots = run_.at("robots");
    if (robots.size() != spec_.uavs.size()) {
      throw std::runtime_error("run checker: the record has " + std::to_string(robots.size()) +
                               " robots, the scenario " + std::to_string(spec_.uavs.size()));
    }
    verdict_.robots = static_cast<int>(robots.size());
    for (std::size_t i = 0; i < robots.size(); ++i) {
      if (robots[i].at("id").get<int>() != spec_.uavs[i].id) {
        throw std::runtime_error("run checker: robot ids differ from the scenario's");
      }
      const std::vector<double> poses =
          numbers(robots[i].at("poses"), &verdict_.non_finite_numbers);
      const std::vector<double> controls =
          numbers(robots[i].at("controls"), &verdict_.non_finite_numbers);
      if (poses.size() != 5u * (steps + 1) || controls.size() != static_cast<std::size_t>(steps)) {
        throw std::runtime_error("run checker: robot " + std::to_string(spec_.uavs[i].id) +
                                 " has " + std::to_string(poses.size() / 5) + " poses and " +
                                 std::to_string(controls.size()) + " controls for " +
                                 std::to_string(steps) + " steps");
      }
      std::vector<Pose> track;
      for (int k = 0; k <= steps; ++k) {
        const double* p = poses.data() + 5 * k;
        track.push_back({p[0], p[1], p[2], p[3], p[4]});
      }
      poses_.push_back(std::move(track));
      controls_.push_back(controls);
    }
    const nlohmann::json& targets = run_.at("targets");
    if (targets.size() != spec_.targets.size()) {
      throw std::runtime_error("run checker: target count differs from the scenario's");
    }
    for (std::size_t j = 0; j < targets.size(); ++j) {
      std::vector<std::optional<Eigen::Vector3d>> estimates(steps + 1);
      const std::vector<double> flat =
          numbers(targets[j].at("estimates"), &verdict_.non_finite_numbers);
      const nlohmann::json& present = targets[j].at("has_estimate");
      std::size_t row = 0;
      for (int k = 0; k <= steps && k < static_cast<int>(present.size()); ++k) {
        if (!present[k].get<bool>()) continue;
        if (3 * row + 2 >= flat.size()) throw std::runtime_error("run checker: short estimates");
        estimates[k] = Eigen::Vector3d(flat[3 * row], flat[3 * row + 1], flat[3 * row + 2]);
        ++row;
      }
      recorded_estimates_.push_back(std::move(estimates));
      final_matrices_.push_back(
          numbers(targets[j].at("final_matrix"), &verdict_.non_finite_numbers));
    }
    for (const nlohmann::json& observation : run_.at("observations")) {
      const std::vector<double> values =
          numbers(observation.at("values"), &verdict_.non_finite_numbers);
      if (values.size() != 2)
        throw std::runtime_error("run checker: an observation is not 2 numbers");
      observations_.push_back(
          {observation.at("step").get<int>(), observation.at("robot").get<int>(),
           observation.at("target").get<int>(), Eigen::Vector2d(values[0], values[1])});
    }
  }

  int uavIndex(int id) const {
    for (std::size_t i = 0; i < spec_.uavs.size(); ++i) {
      if (spec_.uavs[i].id == id) return static_cast<int>(i);
    }
    return -1;
  }
  int targetIndex(int id) const {
    for (std::size_t j = 0; j < spec_.targets.size(); ++j) {
      if (spec_.targets[j].id == id) return static_cast<int>(j);
    }
    return -1;
  }

  Eigen::Matrix2d noiseInformation(const UavSpec& uav) const {
    return Eigen::Vector2d(1.0 / (uav.bearing_stddev * uav.bearing_stddev),
                           1.0 / (uav.elevation_stddev * uav.elevation_stddev))
        .asDiagonal();
  }

  /// Eqs. 16-17 from the recorded observations, and the zones of every step's belief.
  void replayBelief() {
    const int steps = verdict_.steps;
    std::map<int, TargetState> belief;  // by target index
    for (std::size_t j = 0; j < spec_.targets.size(); ++j) {
      const TargetSpec& target = spec_.targets[j];
      if (!target.known_at_start) continue;
      if (!recorded_estimates_[j][0]) {
        note(0, -1, "target " + std::to_string(target.id) + " known at start has no estimate");
        ++verdict_.estimate_mismatches;
        continue;
      }
      const double h = target.prior_stddev_horizontal, v = target.prior_stddev_vertical;
      belief[static_cast<int>(j)] = {
          *recorded_estimates_[j][0],
          Eigen::Vector3d(1 / (h * h), 1 / (h * h), 1 / (v * v)).asDiagonal()};
    }
    std::map<int, std::vector<const Observation*>> by_step;
    for (const Observation& observation : observations_) {
      if (observation.step < 1 || observation.step > steps) {
        note(observation.step, observation.robot, "observation outside steps 1..T");
        ++verdict_.field_of_view_errors;
        continue;
      }
      by_step[observation.step].push_back(&observation);
    }
    zones_.assign(steps + 1, {});
    recordZones(0, belief);
    for (int k = 1; k <= steps; ++k) {
      std::vector<const Observation*> step_observations = by_step[k];
      // Detections of targets not yet in the belief: the lowest robot id initialises.
      std::sort(step_observations.begin(), step_observations.end(),
                [](const Observation* a, const Observation* b) {
                  return std::tie(a->target, a->robot) < std::tie(b->target, b->robot);
                });
      std::map<int, TargetState> initialised = belief;
      std::map<int, std::pair<Eigen::Matrix3d, Eigen::Vector3d>> sums;
      for (const Observation* observation : step_observations) {
        const int i = uavIndex(observation->robot);
        const int j = targetIndex(observation->target);
        if (i < 0 || j < 0) throw std::runtime_error("run checker: unknown id in an observation");
        const UavSpec& uav = spec_.uavs[i];
        const Pose& pose = poses_[i][k];
        const Axes axes = cameraAxes(pose.heading, pose.roll);
        if (!initialised.count(j)) {
          const double bearing = observation->values(0), elevation = observation->values(1);
          const Eigen::Vector3d ray = std::cos(elevation) * std::cos(bearing) * axes.down +
                                      std::cos(elevation) * std::sin(bearing) * axes.left +
                                      std::sin(elevation) * axes.forward;
          const double drop = spec_.ground_height - pose.altitude;
          TargetState state;
          state.estimate = pose.position() + ray * (drop / ray.z());
          const Eigen::Matrix<double, 2, 3> H = jacobian(axes, state.estimate - pose.position());
          state.information = H.transpose() * noiseInformation(uav) * H +
                              spec_.regulariser * Eigen::Matrix3d::Identity();
          state.information(2, 2) +=
              1.0 / (spec_.ground_height_stddev * spec_.ground_height_stddev);
          initialised[j] = state;
          continue;
        }
        const TargetState& linearisation = initialised.at(j);
        const Eigen::Vector3d line_of_sight = linearisation.estimate - pose.position();
        const Eigen::Matrix<double, 2, 3> H = jacobian(axes, line_of_sight);
        Eigen::Vector2d innovation = observation->values - measure(axes, line_of_sight);
        innovation(0) = wrap(innovation(0));
        auto& sum =
            sums.try_emplace(j, Eigen::Matrix3d::Zero(), Eigen::Vector3d::Zero()).first->second;
        sum.first += H.transpose() * noiseInformation(uav) * H;
        sum.second += H.transpose() * noiseInformation(uav) * innovation;
      }
      for (const auto& [j, sum] : sums) {
        TargetState& target = initialised.at(j);
        target.information += sum.first;
        target.estimate += target.information.inverse() * sum.second;
      }
      belief = std::move(initialised);
      recordZones(k, belief);
      compareEstimates(k, belief);
    }
    for (const auto& [j, target] : belief) {
      const std::vector<double>& recorded = final_matrices_[j];
      if (recorded.size() != 9) {
        ++verdict_.estimate_mismatches;
        note(steps, -1, "target " + std::to_string(spec_.targets[j].id) + ": no final matrix");
        continue;
      }
      const Eigen::Matrix3d matrix =
          Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(recorded.data());
      if ((matrix - target.information).norm() > 1e-6 * target.information.norm()) {
        ++verdict_.estimate_mismatches;
        note(steps, -1,
             "target " + std::to_string(spec_.targets[j].id) +
                 ": final information differs from the replay");
      }
    }
  }

  void recordZones(int step, const std::map<int, TargetState>& belief) {
    for (const auto& [j, target] : belief) zones_[step][j] = zoneOf(target, spec_.safety_distance);
  }

  void compareEstimates(int step, const std::map<int, TargetState>& belief) {
    for (std::size_t j = 0; j < spec_.targets.size(); ++j) {
      const auto found = belief.find(static_cast<int>(j));
      const std::optional<Eigen::Vector3d>& recorded = recorded_estimates_[j][step];
      if ((found == belief.end()) != !recorded) {
        ++verdict_.estimate_mismatches;
        note(step, -1,
             "target " + std::to_string(spec_.targets[j].id) +
                 (recorded ? ": estimate recorded but never detected"
                           : ": detected but no estimate recorded"));
        continue;
      }
      if (!recorded) continue;
      const double difference = (*recorded - found->second.estimate).norm();
      verdict_.largest_estimate_difference =
          std::max(verdict_.largest_estimate_difference, difference);
      if (!(difference <= kPositionTolerance)) {
        ++verdict_.estimate_mismatches;
        note(step, -1,
             "target " + std::to_string(spec_.targets[j].id) + ": estimate differs by " +
                 std::to_string(difference) + " m from the replayed EIF");
      }
    }
  }

  /// True if no zone of step k moved out of its disc of the step before, or appeared, within
  /// the last kJumpMemory steps up to k (the zones a violation is judged by).
  bool zonesMovedRecently(int k) const {
    for (int s = std::max(1, k - kJumpMemory + 1); s <= k; ++s) {
      for (const auto& [j, zone] : zones_[s]) {
        const auto before = zones_[s - 1].find(j);
        if (before == zones_[s - 1].end()) return true;
        if ((zone.centre - before->second.centre).norm() + zone.radius >
            before->second.radius + 1e-9) {
          return true;
        }
      }
    }
    return false;
  }

  bool insideArea(const Eigen::Vector2d& point) const {
    return point.x() >= spec_.area_min.x() - 1e-9 && point.y() >= spec_.area_min.y() - 1e-9 &&
           point.x() <= spec_.area_max.x() + 1e-9 && point.y() <= spec_.area_max.y() + 1e-9;
  }

  /// Deepest entry of `points` into a zone not containing `points[0]` (<= 0: clear), and
  /// whether they stay in the area.
  struct ArcVerdict {
    double deepest = -1e300;  ///< Over zones the start is outside of.
    int deepest_zone = -1;
    bool in_area = true;
  };
  ArcVerdict judge(const std::vector<Eigen::Vector2d>& points, int k) const {
    ArcVerdict verdict;
    for (const Eigen::Vector2d& point : points)
      verdict.in_area = verdict.in_area && insideArea(point);
    for (const auto& [j, zone] : zones_[k]) {
      if ((points.front() - zone.centre).norm() < zone.radius) continue;  // judged apart
      for (const Eigen::Vector2d& point : points) {
        const double depth = zone.radius - (point - zone.centre).norm();
        if (depth > verdict.deepest) {
          verdict.deepest = depth;
          verdict.deepest_zone = j;
        }
      }
    }
    return verdict;
  }

  std::vector<double> admissibleRolls(const UavSpec& uav, double current) const {
    const double low = std::max(-uav.bank_limit, current - uav.roll_rate_limit);
    const double high = std::min(uav.bank_limit, current + uav.roll_rate_limit);
    std::vector<double> rolls;
    for (int s = 0; s < kRollSweep; ++s) rolls.push_back(low + (high - low) * s / (kRollSweep - 1));
    return rolls;
  }

  void checkStep(int k, std::size_t i) {
    const UavSpec& uav = spec_.uavs[i];
    const int robot = uav.id;
    const Pose& start = poses_[i][k];
    const Pose& end = poses_[i][k + 1];
    const double roll = controls_[i][k];
    // Kinematics and limits.
    if (std::abs(roll) > uav.bank_limit + 1e-12 ||
        std::abs(roll - start.roll) > uav.roll_rate_limit + 1e-12) {
      ++verdict_.limit_errors;
      note(k, robot, "roll " + std::to_string(roll) + " beyond the bank or roll-rate limit");
    }
    const Pose expected = flown(start, roll, uav.speed, spec_.step_seconds);
    if ((expected.planar() - end.planar()).norm() > kPositionTolerance ||
        std::abs(wrap(expected.heading - end.heading)) > kAngleTolerance || end.roll != roll ||
        end.altitude != start.altitude) {
      ++verdict_.kinematic_errors;
      note(k, robot,
           "pose of step " + std::to_string(k + 1) + " is not the turn under its control");
    }
    const std::vector<Eigen::Vector2d> points = arcPoints(start, roll, uav, spec_.step_seconds);
    // The area.
    const ArcVerdict flown_arc = judge(points, k);
    const bool started_inside = insideArea(points.front());
    if (!flown_arc.in_area) {
      ++verdict_.area_steps_outside;
      if (started_inside) {
        countAreaExit(k, i, start);
        outside_since_[i] = k;
      } else {
        const int since = outside_since_.try_emplace(i, k).first->second;  // k: began outside
        if (returning(end, roll, start.roll, uav) &&
            (k - since) * spec_.step_seconds <= longestReturnSeconds(uav)) {
          ++verdict_.area_steps_returning;
        } else {
          note(k, robot, "outside the working area and not flying a return");
        }
      }
    } else {
      outside_since_.erase(i);
    }
    // Zones the UAV starts inside of, and why it is there: it started there, the step that took
    // it in said why, or else the zone moved over it between two steps.
    for (const auto& [j, zone] : zones_[k]) {
      const std::pair<int, int> key{static_cast<int>(i), j};
      const double start_distance = (points.front() - zone.centre).norm();
      if (!(start_distance < zone.radius)) {
        inside_because_.erase(key);
        continue;
      }
      if (k == 0) {
        inside_because_[key] = ZoneCause::kStartInside;
      } else if (!inside_because_.count(key)) {
        inside_because_[key] = ZoneCause::kEstimateJump;
      }
      const double depth = zone.radius - start_distance;
      verdict_.deepest_zone_entry = std::max(verdict_.deepest_zone_entry, depth);
      ZoneCause cause = inside_because_[key];
      // Going deeper is avoidable when some admissible roll would not have.
      const double end_distance = (points.back() - zone.centre).norm();
      if (end_distance < start_distance) {
        for (double other : admissibleRolls(uav, start.roll)) {
          const Pose alternative = flown(start, other, uav.speed, spec_.step_seconds);
          if ((alternative.planar() - zone.centre).norm() >= start_distance) {
            cause = ZoneCause::kAvoidable;
            break;
          }
        }
      }
      countZoneStep(k, robot, cause, j, depth);
    }
    // Zones entered during the step.
    if (flown_arc.deepest > 0.0) {
      verdict_.deepest_zone_entry = std::max(verdict_.deepest_zone_entry, flown_arc.deepest);
      bool avoidable = false;
      for (double other : admissibleRolls(uav, start.roll)) {
        const ArcVerdict alternative = judge(arcPoints(start, other, uav, spec_.step_seconds), k);
        if (alternative.deepest <= 0.0 && (alternative.in_area || !started_inside)) {
          avoidable = true;
          break;
        }
      }
      // At step 0 no earlier choice exists: an entry no roll avoids is the start's.
      const ZoneCause cause = avoidable               ? ZoneCause::kAvoidable
                              : k == 0                ? ZoneCause::kStartInside
                              : zonesMovedRecently(k) ? ZoneCause::kEstimateJump
                                                      : ZoneCause::kTrapped;
      countZoneStep(k, robot, cause, flown_arc.deepest_zone, flown_arc.deepest);
      for (const auto& [j, zone] : zones_[k]) {
        if ((points.front() - zone.centre).norm() >= zone.radius &&
            (points.back() - zone.centre).norm() < zone.radius) {
          inside_because_[{static_cast<int>(i), j}] = cause;
        }
      }
    }
  }

  // An exit from the area in step k: why no roll kept inside (ZoneCause, as for zones).
  void countAreaExit(int k, std::size_t i, const Pose& start) {
    const UavSpec& uav = spec_.uavs[i];
    bool avoidable = false;
    for (double other : admissibleRolls(uav, start.roll)) {
      const ArcVerdict alternative = judge(arcPoints(start, other, uav, spec_.step_seconds), k);
      avoidable = avoidable || (alternative.in_area && alternative.deepest <= 0.0);
    }
    const ZoneCause cause = avoidable               ? ZoneCause::kAvoidable
                            : k == 0                ? ZoneCause::kStartInside
                            : zonesMovedRecently(k) ? ZoneCause::kEstimateJump
                                                    : ZoneCause::kTrapped;
    ++verdict_.area_exits;
    ++verdict_.area_exits_by_cause[static_cast<int>(cause)];
    note(k, uav.id, "leaves the working area (" + zoneCauseName(cause) + ")");
  }

  // A step flown from outside the area returns when its end heading points into the area, or
  // when it turns as hard as the limits allow (the first part of the shortest return).
  bool returning(const Pose& end, double roll, double previous_roll, const UavSpec& uav) const {
    const Eigen::Vector2d direction(std::cos(end.heading), std::sin(end.heading));
    double enter = 0.0;
    double leave = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 2; ++axis) {
      const double low = spec_.area_min[axis] - end.planar()[axis];
      const double high = spec_.area_max[axis] - end.planar()[axis];
      if (std::abs(direction[axis]) < 1e-12) {
        if (low > 0.0 || high < 0.0) return hardestTurn(roll, previous_roll, uav);
        continue;
      }
      const double a = low / direction[axis];
      const double b = high / direction[axis];
      enter = std::max(enter, std::min(a, b));
      leave = std::min(leave, std::max(a, b));
    }
    return enter <= leave || hardestTurn(roll, previous_roll, uav);
  }

  // However it left, a UAV that turns at the bank limit and then flies straight is back inside
  // within a full circle and a diameter: a return that takes longer is not one (circling
  // outside at the limit forever turns as hard as it may at every step).
  static double longestReturnSeconds(const UavSpec& uav) {
    const double radius = uav.speed * uav.speed / (kGravity * std::tan(uav.bank_limit));
    return (2.0 * std::acos(-1.0) * radius + 2.0 * radius) / uav.speed;
  }

  static bool hardestTurn(double roll, double previous_roll, const UavSpec& uav) {
    const double right = std::min(uav.bank_limit, previous_roll + uav.roll_rate_limit);
    const double left = std::max(-uav.bank_limit, previous_roll - uav.roll_rate_limit);
    return std::abs(roll - right) < 1e-9 || std::abs(roll - left) < 1e-9;
  }

  void countZoneStep(int k, int robot, ZoneCause cause, int target_index, double depth) {
    ++verdict_.zone_steps[static_cast<int>(cause)];
    std::ostringstream text;
    text << "in the zone of target " << spec_.targets[target_index].id << " by " << depth << " m ("
         << zoneCauseName(cause) << ")";
    note(k, robot, text.str());
  }

  void checkFieldOfView() {
    std::set<std::tuple<int, int, int>> seen;  // (step, uav index, target index)
    for (const Observation& observation : observations_) {
      const int i = uavIndex(observation.robot);
      const int j = targetIndex(observation.target);
      if (observation.step < 1 || observation.step > verdict_.steps) continue;
      if (!seen.insert({observation.step, i, j}).second) {
        ++verdict_.field_of_view_errors;
        note(observation.step, observation.robot, "target observed twice in one step");
      }
      const UavSpec& uav = spec_.uavs[i];
      const Pose& pose = poses_[i][observation.step];
      const Axes axes = cameraAxes(pose.heading, pose.roll);
      const Eigen::Vector3d line_of_sight = spec_.targets[j].truth - pose.position();
      if (angleFromAxis(axes, line_of_sight) > uav.half_field_of_view + kAngleTolerance) {
        ++verdict_.field_of_view_errors;
        note(observation.step, observation.robot,
             "observation of target " + std::to_string(observation.target) + " outside the view");
      }
      Eigen::Vector2d error = observation.values - measure(axes, line_of_sight);
      error(0) = wrap(error(0));
      verdict_.measurement_chi2 +=
          error(0) * error(0) / (uav.bearing_stddev * uav.bearing_stddev) +
          error(1) * error(1) / (uav.elevation_stddev * uav.elevation_stddev);
      ++verdict_.observations;
    }
    for (int k = 1; k <= verdict_.steps; ++k) {
      for (std::size_t i = 0; i < spec_.uavs.size(); ++i) {
        const Pose& pose = poses_[i][k];
        const Axes axes = cameraAxes(pose.heading, pose.roll);
        for (std::size_t j = 0; j < spec_.targets.size(); ++j) {
          const Eigen::Vector3d line_of_sight = spec_.targets[j].truth - pose.position();
          if (angleFromAxis(axes, line_of_sight) <
                  spec_.uavs[i].half_field_of_view - kAngleTolerance &&
              !seen.count({k, static_cast<int>(i), static_cast<int>(j)})) {
            ++verdict_.field_of_view_errors;
            note(k, spec_.uavs[i].id,
                 "target " + std::to_string(spec_.targets[j].id) + " in view but not observed");
          }
        }
      }
    }
  }

  struct Observation {
    int step = 0, robot = 0, target = 0;
    Eigen::Vector2d values;
  };

  const nlohmann::json& run_;
  const MissionSpec& spec_;
  Verdict verdict_;
  std::vector<std::vector<Pose>> poses_;       ///< Per UAV, steps 0..T.
  std::vector<std::vector<double>> controls_;  ///< Per UAV, steps 0..T-1.
  std::vector<std::vector<std::optional<Eigen::Vector3d>>> recorded_estimates_;
  std::vector<std::vector<double>> final_matrices_;
  std::vector<Observation> observations_;
  std::vector<std::map<int, Zone>> zones_;                   ///< Per step, by target index.
  std::map<std::pair<int, int>, ZoneCause> inside_because_;  ///< (UAV, target index)
  std::map<std::size_t, int> outside_since_;  ///< UAV index -> the step it left the area
};

}  // namespace

std::string zoneCauseName(ZoneCause cause) {
  switch (cause) {
    case ZoneCause::kAvoidable:
      return "avoidable";
    case ZoneCause::kStartInside:
      return "start inside";
    case ZoneCause::kEstimateJump:
      return "estimate jump";
    case ZoneCause::kTrapped:
      return "trapped";
  }
  return "unknown";
}

bool Verdict::clean() const {
  return kinematic_errors == 0 && limit_errors == 0 && avoidableAreaExits() == 0 &&
         area_steps_outside == area_exits + area_steps_returning && avoidableZoneSteps() == 0 &&
         field_of_view_errors == 0 && estimate_mismatches == 0 && non_finite_numbers == 0;
}

std::string Verdict::summary() const {
  std::ostringstream text;
  text << steps << " steps x " << robots << " UAVs: " << kinematic_errors << " kinematic, "
       << limit_errors << " limit, " << area_exits << " area exits (" << area_exits_by_cause[0]
       << " avoidable / " << area_exits_by_cause[3] << " trapped / " << area_exits_by_cause[1]
       << " start inside / " << area_exits_by_cause[2] << " estimate jump; " << area_steps_outside
       << " steps outside, " << area_steps_returning << " of them returning), zone steps "
       << zone_steps[0] << " avoidable / " << zone_steps[3] << " trapped / " << zone_steps[1]
       << " start inside / " << zone_steps[2] << " estimate jump (deepest " << deepest_zone_entry
       << " m), " << field_of_view_errors << " field-of-view, " << estimate_mismatches
       << " estimate mismatches (largest " << largest_estimate_difference << " m), "
       << non_finite_numbers << " non-finite";
  for (const Finding& finding : findings) {
    text << "\n  step " << finding.step << " robot " << finding.robot << ": " << finding.what;
  }
  return text.str();
}

Verdict checkGeolocationRun(const nlohmann::json& run, const MissionSpec& spec) {
  return RunCheck(run, spec).check();
}

}  // namespace igmpc::check
