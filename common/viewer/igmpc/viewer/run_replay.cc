// SPDX-License-Identifier: Apache-2.0
#include "igmpc/viewer/run_replay.h"

#include <Eigen/LU>
#include <map>

#include "igmpc/core/error.h"

namespace igmpc::viewer {
namespace {

std::vector<NoGoZone> zonesOf(const std::vector<ZoneRecord>& records) {
  std::vector<NoGoZone> zones;
  for (const ZoneRecord& record : records) {
    zones.push_back(NoGoZone{record.target, {record.centre_x, record.centre_y}, record.radius});
  }
  return zones;
}

void expectSize(std::size_t size, std::size_t expected, const std::string& source,
                const std::string& field) {
  if (size != expected) {
    throw InvalidArgument(source + ": " + field + " holds " + std::to_string(size) +
                          " entries; expected " + std::to_string(expected) +
                          " (steps + 1) to replay it");
  }
}

}  // namespace

RunReplay::RunReplay(const MissionRecord& record, const std::string& source) {
  if (record.mission != "geolocation") {
    throw InvalidArgument(source + ": mission is \"" + record.mission +
                          "\"; the viewer replays geolocation records only");
  }
  const std::size_t states = static_cast<std::size_t>(record.steps) + 1;
  layout_.scenario = record.scenario;
  layout_.steps = record.steps;
  layout_.step_seconds = record.step_seconds;
  layout_.area.min_corner = {record.area_min_x, record.area_min_y};
  layout_.area.max_corner = {record.area_max_x, record.area_max_y};
  for (const RobotTrack& robot : record.robots) {
    layout_.uavs.push_back(robot.id);
    expectSize(robot.poses.size(), states, source,
               "robots[" + std::to_string(robot.id.value) + "].poses");
  }
  for (const TargetTrack& target : record.targets) layout_.targets.push_back(target.id);
  expectSize(record.objective_values.size(), states, source, "objective_values");
  expectSize(record.objective_names.size(), states, source, "objective_names");

  // The zone snapshots the record keeps, by step.
  std::map<int, std::vector<NoGoZone>> zone_snapshots{{0, zonesOf(record.initial_zones)}};
  for (const ZonesAtStep& at : record.intermediate_zones)
    zone_snapshots[at.step] = zonesOf(at.zones);
  zone_snapshots[record.steps] = zonesOf(record.final_zones);

  for (std::size_t k = 0; k < states; ++k) {
    const int step = static_cast<int>(k);
    ReplayStep replay;
    replay.step = step;
    for (const RobotTrack& robot : record.robots) {
      const std::vector<double>& p = robot.poses[k];
      if (p.size() < 5) {
        throw InvalidArgument(source + ": robots[" + std::to_string(robot.id.value) + "].poses[" +
                              std::to_string(k) + "] holds " + std::to_string(p.size()) +
                              " numbers; expected 5 (x, y, altitude, heading, roll)");
      }
      replay.poses.emplace_back(robot.id, UavPose{p[0], p[1], p[2], p[3], p[4]});
    }
    replay.estimate.step = step;
    for (const TargetTrack& target : record.targets) {
      if (k >= target.estimates.size() || target.estimates[k].size() != 3) continue;
      TargetView view{target.id, Eigen::Vector3d(target.estimates[k].data()), std::nullopt};
      if (k + 1 == states && target.final_matrix.size() == 9) {
        const Eigen::Matrix3d information =
            Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
                target.final_matrix.data());
        view.covariance = information.inverse();
      }
      replay.estimate.targets.push_back(view);
    }
    replay.estimate.zones = std::prev(zone_snapshots.upper_bound(step))->second;
    replay.estimate.objective_name = record.objective_names[k];
    replay.estimate.objective_value = record.objective_values[k];
    steps_.push_back(std::move(replay));
  }
}

void RunReplay::apply(std::size_t index, MissionView& view) const {
  const ReplayStep& replay = steps_.at(index);
  for (const auto& [robot, pose] : replay.poses) view.setPose(robot, replay.step, pose);
  view.setEstimate(replay.estimate);
}

}  // namespace igmpc::viewer
