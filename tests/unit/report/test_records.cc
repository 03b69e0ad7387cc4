// SPDX-License-Identifier: Apache-2.0
#include "test_records.h"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

namespace igmpc::report::testing {

std::vector<double> rowMajor(const Eigen::MatrixXd& matrix) {
  std::vector<double> values;
  for (Eigen::Index r = 0; r < matrix.rows(); ++r) {
    for (Eigen::Index c = 0; c < matrix.cols(); ++c) values.push_back(matrix(r, c));
  }
  return values;
}

int countOccurrences(const std::string& text, const std::string& needle) {
  int count = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + needle.size())) {
    ++count;
  }
  return count;
}

std::string attributeOf(const std::string& markup, const std::string& marker,
                        const std::string& name) {
  const std::size_t at = markup.find(marker);
  if (at == std::string::npos) return "";
  const std::size_t start = markup.rfind('<', at);
  const std::size_t end = markup.find('>', at);
  const std::string tag = markup.substr(start, end - start);
  const std::string key = " " + name + "=\"";
  const std::size_t value = tag.find(key);
  if (value == std::string::npos) return "";
  const std::size_t first = value + key.size();
  return tag.substr(first, tag.find('"', first) - first);
}

std::vector<std::string> startTags(const std::string& markup, const std::string& name,
                                   const std::vector<std::string>& required) {
  std::vector<std::string> tags;
  const std::string opening = "<" + name + " ";
  for (std::size_t at = markup.find(opening); at != std::string::npos;
       at = markup.find(opening, at + 1)) {
    const std::string tag = markup.substr(at, markup.find('>', at) - at + 1);
    bool all = true;
    for (const std::string& part : required) all = all && tag.find(part) != std::string::npos;
    if (all) tags.push_back(tag);
  }
  return tags;
}

namespace {

Eigen::Matrix2d rotated(double angle, double major_variance, double minor_variance) {
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(angle).toRotationMatrix();
  return rotation * Eigen::Vector2d(major_variance, minor_variance).asDiagonal() *
         rotation.transpose();
}

}  // namespace

MissionRecord geolocationRecord() {
  MissionRecord record;
  record.scenario = "two_uavs_three_targets";
  record.mission = "geolocation";
  record.strategy = "mpc";
  record.horizon = 3;
  record.options = 5;
  record.seed = 7;
  record.steps = 60;
  record.step_seconds = 1.0;
  record.matrix_kind = "information";
  record.final_objective_name = "min_eigenvalue(information)";
  record.area_min_x = -400.0;
  record.area_min_y = -350.0;
  record.area_max_x = 450.0;
  record.area_max_y = 400.0;

  const double centres[2][2] = {{-40.0, 10.0}, {90.0, 60.0}};
  const double radii[2] = {160.0, 120.0};
  const double altitudes[2] = {120.0, 150.0};
  for (int i = 0; i < 2; ++i) {
    RobotTrack robot;
    robot.id = RobotId(i);
    for (int k = 0; k <= record.steps; ++k) {
      const double phase = (i == 0 ? 1.0 : -1.0) * 30.0 * k / radii[i] + i;
      robot.poses.push_back({centres[i][0] + radii[i] * std::cos(phase),
                             centres[i][1] + radii[i] * std::sin(phase), altitudes[i],
                             phase + (i == 0 ? 1.0 : -1.0) * std::numbers::pi / 2, 0.3});
      if (k < record.steps) robot.controls.push_back({0.3});
    }
    record.robots.push_back(robot);
  }

  const double truths[4][3] = {
      {-50.0, 30.0, 0.0}, {80.0, -40.0, 2.0}, {120.0, 90.0, -1.0}, {300.0, -250.0, 0.0}};
  const double angles[3] = {0.5, -1.0, 1.4};
  for (int t = 0; t < 4; ++t) {
    TargetTrack target;
    target.id = TargetId(t);
    target.truth = {truths[t][0], truths[t][1], truths[t][2]};
    for (int k = 0; k <= record.steps; ++k) {
      if (t == 3 || (t == 2 && k < 10)) {
        target.estimates.push_back({});
        continue;
      }
      const double shrink = 20.0 / (1.0 + 0.2 * k);
      target.estimates.push_back({truths[t][0] + shrink * std::cos(t + k),
                                  truths[t][1] + shrink * std::sin(t + k),
                                  truths[t][2] + 3.0 * shrink});
    }
    if (t < 3) {
      Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
      covariance.topLeftCorner<2, 2>() = rotated(angles[t], 16.0 + 8.0 * t, 4.0);
      covariance(2, 2) = 100.0;
      covariance(0, 2) = covariance(2, 0) = 6.0;  // Horizontal-vertical correlation.
      target.final_matrix = rowMajor(covariance.inverse());
    }
    record.targets.push_back(target);
  }
  for (int t = 0; t < 3; ++t) {
    record.initial_zones.push_back({TargetId(t), truths[t][0] + 8.0, truths[t][1] - 5.0, 69.0});
    record.final_zones.push_back({TargetId(t), truths[t][0] + 1.0, truths[t][1] - 1.0, 32.0});
  }
  // The zones at steps 15, 30 and 45, between the initial (69 m) and the final (32 m) ones.
  for (int i = 1; i <= 3; ++i) {
    ZonesAtStep at_step{15 * i, {}};
    for (int t = 0; t < 3; ++t) {
      at_step.zones.push_back(
          {TargetId(t), truths[t][0] + 8.0 - 1.75 * i, truths[t][1] - 5.0 + i, 69.0 - 9.0 * i});
    }
    record.intermediate_zones.push_back(at_step);
  }
  for (int k = 0; k <= record.steps; ++k) {
    record.objective_names.push_back(record.final_objective_name);
    record.objective_values.push_back(0.0025 * std::pow(1.15, k));
    if (k < record.steps) {
      record.planning_seconds.push_back(0.002 + 0.0001 * (k % 7));
      record.horizon_steps.push_back(3);
    }
  }
  record.final_objective_value = record.objective_values.back();
  record.observations.push_back({4, RobotId(0), TargetId(0), {0.1, -0.9}});
  record.horizon_doublings = 2;
  return record;
}

MissionRecord splamRecord() {
  MissionRecord record;
  record.scenario = "splam_20_features";
  record.mission = "splam";
  record.strategy = "greedy";
  record.horizon = 1;
  record.options = 5;
  record.seed = 3;
  record.steps = 200;
  record.step_seconds = 0.4;
  record.matrix_kind = "covariance";
  record.final_objective_name = "trace_per_row(covariance)";
  record.area_min_x = -10.0;
  record.area_min_y = -10.0;
  record.area_max_x = 10.0;
  record.area_max_y = 10.0;

  RobotTrack robot;
  robot.id = RobotId(0);
  for (int k = 0; k <= record.steps; ++k) {
    const double s = 0.04 * k;
    const double x = 7.0 * std::sin(s) * std::cos(0.3 * s);
    const double y = 6.0 * std::sin(1.7 * s) - 1.0;
    robot.poses.push_back({x, y, s});
    robot.estimated_poses.push_back({x + 0.004 * k, y - 0.003 * k, s + 0.01});
    if (k < record.steps) robot.controls.push_back({0.5, 0.1});
  }
  record.robots.push_back(robot);

  for (int f = 0; f < 20; ++f) {
    TargetTrack feature;
    feature.id = TargetId(f);
    const double x = -9.0 + 18.0 * std::fmod(0.37 * f * f + 0.11 * f, 1.0);
    const double y = -9.0 + 18.0 * std::fmod(0.61 * f + 0.13, 1.0);
    feature.truth = {x, y};
    const bool seen = f < 15;
    for (int k = 0; k <= record.steps; ++k) {
      if (!seen || k < 5 * f) {
        feature.estimates.push_back({});
      } else {
        feature.estimates.push_back({x + 0.1 * std::cos(f), y + 0.1 * std::sin(f)});
      }
    }
    if (seen) {
      feature.final_matrix = rowMajor(rotated(0.3 * f, 0.02 + 0.01 * f, 0.005));
      record.final_zones.push_back({feature.id, x, y, 0.3 + 2.4477 * std::sqrt(0.02 + 0.01 * f)});
    }
    record.targets.push_back(feature);
  }
  for (int k = 0; k <= record.steps; ++k) {
    record.objective_names.push_back(record.final_objective_name);
    record.objective_values.push_back(0.5 / (1.0 + 0.05 * k));
    if (k < record.steps) record.planning_seconds.push_back(0.0004);
  }
  record.final_objective_value = record.objective_values.back();
  return record;
}

}  // namespace igmpc::report::testing
