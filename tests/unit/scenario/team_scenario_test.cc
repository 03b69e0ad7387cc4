// SPDX-License-Identifier: Apache-2.0
// The generator of the scaling runs' scenarios: what it writes loads, with the team asked for,
// every UAV starting inside the area and no two UAVs at one altitude.
#include "igmpc/scenario/team_scenario.h"

#include <gtest/gtest.h>

#include <set>

#include "igmpc/core/error.h"
#include "igmpc/scenario/scenario.h"

namespace igmpc {
namespace {

TEST(TeamScenario, WhatItWritesLoadsWithTheTeamAskedFor) {
  for (const auto& [uavs, targets] :
       std::vector<std::pair<int, int>>{{1, 1}, {2, 3}, {8, 20}, {16, 100}, {32, 7}}) {
    TeamScenario spec;
    spec.uavs = uavs;
    spec.targets = targets;
    spec.steps = 7;
    spec.strategy = "mpc";
    spec.horizon = 2;
    spec.options = 2;
    const Scenario scenario = parseScenario(teamScenarioText(spec), "team");
    const auto& config = std::get<GeolocationMissionConfig>(scenario.mission);
    ASSERT_EQ(config.uavs.size(), static_cast<std::size_t>(uavs));
    ASSERT_EQ(config.targets.size(), static_cast<std::size_t>(targets));
    EXPECT_EQ(config.steps, 7);
    EXPECT_EQ(config.planner.strategy, Strategy::kMpc);
    EXPECT_EQ(config.planner.horizon, 2);
    std::set<double> altitudes;
    for (const GeolocationUavConfig& uav : config.uavs) {
      EXPECT_EQ(uav.roll_options.size(), 2u);
      EXPECT_TRUE(config.area.contains(Eigen::Vector2d(uav.initial_pose.x, uav.initial_pose.y)));
      altitudes.insert(uav.initial_pose.altitude);
    }
    EXPECT_EQ(altitudes.size(), static_cast<std::size_t>(uavs));
    for (const GeolocationTargetConfig& target : config.targets) {
      EXPECT_TRUE(config.area.contains(target.position.head<2>()));
    }
  }
}

TEST(TeamScenario, ATeamItCannotMakeIsRefusedNamingTheField) {
  TeamScenario spec;
  spec.options = 4;
  try {
    teamScenarioText(spec);
    FAIL() << "4 options accepted";
  } catch (const InvalidArgument& error) {
    EXPECT_NE(std::string(error.what()).find("options"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace igmpc
