// SPDX-License-Identifier: Apache-2.0
#include "services/coordinator/coordinator_journal.h"

#include <nlohmann/json.hpp>

#include "igmpc/logging.h"

namespace igmpc::runtime {
namespace {

using nlohmann::json;

json posesJson(const std::vector<UavPose>& poses) {
  json out = json::array();
  for (const UavPose& pose : poses) {
    out.push_back({pose.x, pose.y, pose.altitude, pose.heading, pose.roll});
  }
  return out;
}

std::vector<UavPose> posesFrom(const json& in) {
  std::vector<UavPose> poses;
  for (const json& pose : in) {
    poses.push_back({pose.at(0).get<double>(), pose.at(1).get<double>(), pose.at(2).get<double>(),
                     pose.at(3).get<double>(), pose.at(4).get<double>()});
  }
  return poses;
}

GeolocationStepRecord stepFrom(const json& line) {
  GeolocationStepRecord step;
  step.poses = posesFrom(line.at("poses"));
  step.next_poses = posesFrom(line.at("next_poses"));
  for (const json& observation : line.at("observations")) {
    CameraObservation value;
    value.step = observation.at(0).get<int>();
    value.robot = RobotId(observation.at(1).get<int>());
    value.target = TargetId(observation.at(2).get<int>());
    value.measurement = {observation.at(3).get<double>(), observation.at(4).get<double>()};
    step.observations.push_back(value);
  }
  const json& planning = line.at("planning");
  step.planning = {planning.at(0).get<double>(), planning.at(1).get<int>(),
                   planning.at(2).get<int>(),    planning.at(3).get<bool>(),
                   planning.at(4).get<bool>(),   planning.at(5).get<bool>(),
                   planning.at(6).get<bool>()};
  step.budget_seconds = line.at("budget_seconds").get<double>();
  return step;
}

}  // namespace

CoordinatorJournal::CoordinatorJournal(std::string path, std::uint64_t mission_tag, bool resume)
    : journal_(std::move(path), "coordinator", mission_tag, resume) {
  for (const auto& [number, payload] : journal_.steps()) {
    try {
      GeolocationStepRecord step = stepFrom(json::parse(payload));
      step.step = number;
      steps_[number] = std::move(step);
    } catch (const std::exception& error) {
      log()->warn("coordinator: {}: step {} of the journal unreadable ({}); ignored",
                  journal_.path(), number, error.what());
    }
  }
}

void CoordinatorJournal::append(const GeolocationStepRecord& step) {
  json observations = json::array();
  for (const CameraObservation& value : step.observations) {
    observations.push_back({value.step, value.robot.value, value.target.value,
                            value.measurement.x(), value.measurement.y()});
  }
  const PlanningSummary& planning = step.planning;
  const json line = {
      {"poses", posesJson(step.poses)},
      {"next_poses", posesJson(step.next_poses)},
      {"observations", observations},
      {"planning",
       {planning.seconds, planning.horizon_steps, planning.doublings, planning.timeout,
        planning.infeasible, planning.refinement_tried, planning.refinement_accepted}},
      {"budget_seconds", step.budget_seconds}};
  journal_.append(step.step, line.dump());
}

}  // namespace igmpc::runtime
