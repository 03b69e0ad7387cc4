// SPDX-License-Identifier: Apache-2.0
// Plans one step of a two-UAV geolocation mission with igmpc's core API: the mission is built in
// code, the planner looks 4 decisions ahead and the first joint roll is printed. Exits 0 if the
// planner searched the whole tree and returned one of each UAV's roll options, 1 otherwise.
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/objectives/objective.h"
#include "igmpc/planning/geolocation_planner.h"

namespace {

constexpr double kDegree = M_PI / 180.0;

igmpc::GeolocationUavConfig uav(int id, double x, double y, double altitude, double heading_deg) {
  igmpc::GeolocationUavConfig config;
  config.id = igmpc::RobotId(id);
  config.initial_pose.x = x;
  config.initial_pose.y = y;
  config.initial_pose.altitude = altitude;
  config.initial_pose.heading = heading_deg * kDegree;
  config.model.speed = 30.0;
  config.model.bank_limit = 45.0 * kDegree;
  config.camera.half_field_of_view = 15.0 * kDegree;
  config.camera.bearing_stddev = 1.5 * kDegree;
  config.camera.elevation_stddev = 1.5 * kDegree;
  config.roll_options = {0.0, -30.0 * kDegree, 30.0 * kDegree};
  return config;
}

igmpc::GeolocationTargetConfig target(int id, double x, double y) {
  igmpc::GeolocationTargetConfig config;
  config.id = igmpc::TargetId(id);
  config.position = {x, y, 0.0};
  config.prior_stddev_horizontal = 15.0;
  config.prior_stddev_vertical = 5.0;
  return config;
}

}  // namespace

int main() {
  igmpc::GeolocationMissionConfig mission;
  mission.step_seconds = 1.5;
  mission.uavs = {uav(0, 37.6, 272.4, 400.0, 34.2), uav(1, 199.1, 123.4, 450.0, 152.8)};
  mission.targets = {target(0, 0.0, 0.0), target(1, 300.0, 200.0), target(2, -200.0, 400.0)};
  mission.safety_distance = 10.0;
  mission.area.min_corner = {-800.0, -600.0};
  mission.area.max_corner = {900.0, 1000.0};
  mission.planner.horizon = 4;

  // The belief the mission starts from (a prior around each target), and the planner.
  const igmpc::GeolocationBelief belief = igmpc::initialGeolocationBelief(mission);
  const igmpc::GeolocationPlanner planner(igmpc::geolocationPlannerConfig(mission));
  std::vector<igmpc::UavPose> poses;
  for (const igmpc::GeolocationUavConfig& config : mission.uavs) {
    poses.push_back(config.initial_pose);
  }

  // Maximise the smallest eigenvalue of the targets' information (the paper's eq. 20).
  const igmpc::Objective objective(igmpc::Measure::kMinEigenvalue,
                                   igmpc::MatrixKind::kInformation);
  std::mt19937_64 random(1);
  const igmpc::GeolocationPlanningResult result =
      planner.plan(poses, belief, objective, random, igmpc::Deadline::never());
  const std::vector<double> controls = planner.firstControls(result, poses);

  std::printf("status %s, %d steps ahead, %lld nodes, predicted %s %.6g\n",
              igmpc::plannerStatusName(result.plan.status).c_str(),
              result.plan.horizonSteps(), static_cast<long long>(result.plan.nodes_expanded),
              objective.name().c_str(), result.plan.score);
  bool ok = result.plan.status == igmpc::PlannerStatus::kExactSolution &&
            controls.size() == mission.uavs.size();
  for (std::size_t i = 0; i < controls.size(); ++i) {
    std::printf("UAV %d: roll %+.1f deg\n", mission.uavs[i].id.value, controls[i] / kDegree);
    bool is_option = false;
    for (double option : mission.uavs[i].roll_options) {
      is_option = is_option || std::abs(option - controls[i]) < 1e-12;
    }
    ok = ok && is_option;
  }
  return ok ? 0 : 1;
}
