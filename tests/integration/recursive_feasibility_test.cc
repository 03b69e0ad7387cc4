// SPDX-License-Identifier: Apache-2.0
// Recursive feasibility of the geolocation planner as a field user meets it (issue 18, item 1):
// the scenario that flew UAVs out of the area for good, and UAVs that start outside it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <variant>

#include "igmpc/core/angles.h"
#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/scenario/scenario.h"

namespace igmpc {
namespace {

GeolocationMissionConfig paperMission() {
  const Scenario scenario =
      loadScenario(std::string(IGMPC_SOURCE_DIR) + "/scenarios/geolocation_paper.textproto");
  return std::get<GeolocationMissionConfig>(scenario.mission);
}

/// The paper's mission with slow, gentle UAVs and wide priors: bank limit 20 deg, 15 deg of roll
/// a step, options {0, -15, 15} deg, fixed roll 15 deg, priors of 50 m and 10 m. At 73845c6 MPC
/// N = 5 flew UAV 0 out of the area on seeds 1, 5 and 8 and on straight for good.
GeolocationMissionConfig gentleMission(Strategy strategy, std::uint64_t seed) {
  GeolocationMissionConfig config = paperMission();
  for (GeolocationUavConfig& uav : config.uavs) {
    uav.model.bank_limit = degreesToRadians(20.0);
    uav.model.roll_rate_limit = degreesToRadians(15.0);
    uav.roll_options = {0.0, degreesToRadians(-15.0), degreesToRadians(15.0)};
    uav.fixed_roll = degreesToRadians(15.0);
  }
  for (GeolocationTargetConfig& target : config.targets) {
    target.prior_stddev_horizontal = 50.0;
    target.prior_stddev_vertical = 10.0;
  }
  config.planner.strategy = strategy;
  config.planner.horizon = strategy == Strategy::kMpc ? 5 : 1;
  config.seed = seed;
  config.steps = 50;
  return config;
}

/// Steps (of 0..T) at which robot `robot` is outside the area.
std::vector<int> stepsOutside(const MissionRecord& record, const WorkingArea& area, int robot) {
  std::vector<int> outside;
  const std::vector<std::vector<double>>& poses = record.robots[robot].poses;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    if (!area.contains({poses[k][0], poses[k][1]})) outside.push_back(static_cast<int>(k));
  }
  return outside;
}

struct GentleCase {
  Strategy strategy;
  std::uint64_t seed;
};

class GentleUavs : public ::testing::TestWithParam<GentleCase> {};

TEST_P(GentleUavs, StayInsideTheAreaAndOutOfEveryZoneTheyCanAvoid) {
  const GeolocationMissionConfig config = gentleMission(GetParam().strategy, GetParam().seed);
  const MissionRecord record = runGeolocationMission(config);
  EXPECT_EQ(record.violations.area, 0);
  EXPECT_EQ(record.violations.avoidable, 0);
  for (int robot = 0; robot < static_cast<int>(record.robots.size()); ++robot) {
    EXPECT_TRUE(stepsOutside(record, config.area, robot).empty()) << "robot " << robot;
  }
  // MPC finds a plan of the full horizon on more steps than at 73845c6, where seed 1 had 41 of 50
  // steps with none and flew a one-step prefix of an infeasible tree; on the others the safe
  // fallback flies (measured: 17 and 30 of 50 on seeds 1 and 5).
  if (GetParam().strategy == Strategy::kMpc) {
    EXPECT_LT(record.infeasible_steps, 41);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Issue18Scenario, GentleUavs,
    ::testing::Values(GentleCase{Strategy::kMpc, 1}, GentleCase{Strategy::kMpc, 5},
                      GentleCase{Strategy::kMpc, 8}, GentleCase{Strategy::kGreedy, 1},
                      GentleCase{Strategy::kFixed, 1}, GentleCase{Strategy::kFixed, 2},
                      GentleCase{Strategy::kRandom, 1}, GentleCase{Strategy::kRandom, 2},
                      GentleCase{Strategy::kRandom, 3}),
    [](const auto& info) {
      return strategyName(info.param.strategy) + "_seed" + std::to_string(info.param.seed);
    });

class StartOutside : public ::testing::TestWithParam<Strategy> {};

/// UAV 0 starts 400 m east of the area heading away from it. It must turn back at once, be
/// inside within the time the shortest return takes (half a turn at the bank limit, the way
/// back, a roll-in), never get farther out than that turn allows, and never leave again.
TEST_P(StartOutside, TheUavFliesTheShortestWayBackAndStaysIn) {
  GeolocationMissionConfig config = paperMission();
  config.planner.strategy = GetParam();
  config.planner.horizon = GetParam() == Strategy::kMpc ? 3 : 1;
  config.steps = 60;
  UavPose& start = config.uavs[0].initial_pose;
  start.x = config.area.max_corner.x() + 400.0;
  start.y = 200.0;
  start.heading = 0.0;  // east, away from the area
  const MissionRecord record = runGeolocationMission(config);

  const UavParameters& model = config.uavs[0].model;
  const double radius = model.speed * model.speed / (9.80665 * std::tan(model.bank_limit));
  const double step = model.speed * config.step_seconds;
  const int bound = static_cast<int>(std::ceil((400.0 + kPi * radius + 2.0 * radius) / step)) + 2;
  const std::vector<int> outside = stepsOutside(record, config.area, 0);
  ASSERT_FALSE(outside.empty());
  EXPECT_EQ(outside.front(), 0);
  // Outside on consecutive steps from the start only: back in once, and in for good.
  EXPECT_EQ(outside.back(), static_cast<int>(outside.size()) - 1);
  EXPECT_LE(static_cast<int>(outside.size()), bound);
  double farthest = 0.0;
  for (const std::vector<double>& pose : record.robots[0].poses) {
    farthest = std::max(farthest, config.area.distanceOutside({pose[0], pose[1]}));
  }
  EXPECT_LE(farthest, 400.0 + 2.0 * radius + step);
  EXPECT_TRUE(stepsOutside(record, config.area, 1).empty());
  EXPECT_EQ(record.violations.avoidable, 0);
}

INSTANTIATE_TEST_SUITE_P(EveryStrategy, StartOutside,
                         ::testing::Values(Strategy::kMpc, Strategy::kGreedy, Strategy::kFixed,
                                           Strategy::kRandom),
                         [](const auto& info) { return strategyName(info.param); });

}  // namespace
}  // namespace igmpc
