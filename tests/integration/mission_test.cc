// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>
#include <vector>

#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/mission/splam_mission.h"
#include "igmpc/models/unicycle_model.h"
#include "igmpc/scenario/run_record_io.h"
#include "igmpc/scenario/scenario.h"
#include "igmpc/scenario/scenario_overrides.h"

namespace igmpc {
namespace {

Scenario shipped(const std::string& name) {
  return loadScenario(std::string(IGMPC_SOURCE_DIR) + "/scenarios/" + name);
}

MissionRecord runScenario(const Scenario& scenario) {
  if (const auto* geolocation = std::get_if<GeolocationMissionConfig>(&scenario.mission)) {
    return runGeolocationMission(*geolocation);
  }
  return runSplamMission(std::get<SplamMissionConfig>(scenario.mission));
}

TEST(Mission, SameSeedGivesTheSameRunRecordApartFromTiming) {
  for (const char* name : {"geolocation_paper.textproto", "splam_paper.textproto"}) {
    ScenarioOverrides overrides;
    overrides.steps = 15;
    overrides.horizon = 3;
    const Scenario scenario = applyOverrides(shipped(name), overrides);
    const std::string first = runRecordToJson(runScenario(scenario), false);
    const std::string second = runRecordToJson(runScenario(scenario), false);
    EXPECT_EQ(first, second) << name;
    overrides.seed = 12345;  // and another seed really changes the record
    const std::string other =
        runRecordToJson(runScenario(applyOverrides(scenario, overrides)), false);
    EXPECT_NE(first, other) << name;
  }
}

struct StrategyCase {
  const char* scenario;
  Strategy strategy;
  int steps;
};

class EveryStrategy : public ::testing::TestWithParam<StrategyCase> {};

TEST_P(EveryStrategy, NoExecutedStepViolatesAHardConstraint) {
  ScenarioOverrides overrides;
  overrides.strategy = GetParam().strategy;
  overrides.steps = GetParam().steps;
  overrides.horizon = 3;
  for (std::uint64_t seed : {1, 2, 3}) {
    overrides.seed = seed;
    const MissionRecord record =
        runScenario(applyOverrides(shipped(GetParam().scenario), overrides));
    EXPECT_EQ(record.constraint_violations, 0) << "seed " << seed;
    ASSERT_EQ(static_cast<int>(record.objective_values.size()), GetParam().steps + 1);
    // Bank limit of every applied roll (geolocation) is part of the violation check; check it
    // directly too.
    if (record.mission == "geolocation") {
      for (const RobotTrack& robot : record.robots) {
        for (const auto& control : robot.controls) EXPECT_LE(std::abs(control[0]), 0.7854 + 1e-9);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    ShippedScenarios, EveryStrategy,
    ::testing::Values(StrategyCase{"geolocation_paper.textproto", Strategy::kMpc, 40},
                      StrategyCase{"geolocation_paper.textproto", Strategy::kGreedy, 40},
                      StrategyCase{"geolocation_paper.textproto", Strategy::kRandom, 40},
                      StrategyCase{"geolocation_paper.textproto", Strategy::kFixed, 40},
                      StrategyCase{"splam_paper.textproto", Strategy::kMpc, 300},
                      StrategyCase{"splam_paper.textproto", Strategy::kGreedy, 300},
                      StrategyCase{"splam_paper.textproto", Strategy::kRandom, 300},
                      StrategyCase{"splam_paper.textproto", Strategy::kFixed, 300},
                      StrategyCase{"splam_table1.textproto", Strategy::kMpc, 200},
                      StrategyCase{"splam_table1.textproto", Strategy::kFixed, 200}),
    [](const auto& info) {
      std::string name = std::string(info.param.scenario);
      name = name.substr(0, name.find('.')) + "_" + strategyName(info.param.strategy);
      return name;
    });

TEST(Mission, GeolocationRecordsTheZonesOfThreeIntermediateStepsAsTheyShrink) {
  EXPECT_EQ(intermediateZoneSteps(50), (std::vector<int>{13, 25, 38}));
  EXPECT_EQ(intermediateZoneSteps(4), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(intermediateZoneSteps(2), (std::vector<int>{1}));
  EXPECT_TRUE(intermediateZoneSteps(1).empty());
  ScenarioOverrides overrides;
  overrides.steps = 20;
  overrides.horizon = 2;
  const Scenario scenario = applyOverrides(shipped("geolocation_paper.textproto"), overrides);
  const MissionRecord record = runScenario(scenario);
  ASSERT_EQ(record.intermediate_zones.size(), 3u);
  std::vector<const std::vector<ZoneRecord>*> in_order{&record.initial_zones};
  for (std::size_t i = 0; i < 3; ++i) {
    const ZonesAtStep& at_step = record.intermediate_zones[i];
    EXPECT_EQ(at_step.step, intermediateZoneSteps(20)[i]);
    in_order.push_back(&at_step.zones);
    // The zones of a step surround the estimates of that step.
    for (const ZoneRecord& zone : at_step.zones) {
      const TargetTrack& target = record.targets.at(static_cast<std::size_t>(zone.target.value));
      const std::vector<double>& estimate =
          target.estimates.at(static_cast<std::size_t>(at_step.step));
      ASSERT_FALSE(estimate.empty()) << "target " << zone.target.value;
      EXPECT_EQ(zone.centre_x, estimate[0]);
      EXPECT_EQ(zone.centre_y, estimate[1]);
    }
  }
  in_order.push_back(&record.final_zones);
  // Information only grows, so each target's zone never grows from one snapshot to the next.
  for (std::size_t i = 1; i < in_order.size(); ++i) {
    for (const ZoneRecord& zone : *in_order[i]) {
      for (const ZoneRecord& before : *in_order[i - 1]) {
        if (before.target == zone.target) {
          EXPECT_LE(zone.radius, before.radius + 1e-9) << i;
        }
      }
    }
  }
  EXPECT_LT(record.final_zones.front().radius, record.initial_zones.front().radius);
  // SPLAM keeps none.
  overrides.steps = 10;
  EXPECT_TRUE(runScenario(applyOverrides(shipped("splam_paper.textproto"), overrides))
                  .intermediate_zones.empty());
}

TEST(Mission, ObjectiveScheduleSwitchesTheObjectiveMidMission) {
  Scenario scenario = shipped("geolocation_paper.textproto");
  auto& config = std::get<GeolocationMissionConfig>(scenario.mission);
  config.steps = 6;
  config.planner.horizon = 2;
  config.objective_schedule = {{0, Measure::kMinEigenvalue}, {3, Measure::kTrace}};
  const MissionRecord record = runGeolocationMission(config);
  ASSERT_EQ(record.objective_names.size(), 7u);
  EXPECT_EQ(record.objective_names[2], "min_eig(information)");
  EXPECT_EQ(record.objective_names[3], "trace(information)");
  EXPECT_EQ(record.final_objective_name, "min_eig(information)");
}

TEST(Mission, SplamRobotFollowsItsControlsExactlyWhenTheSimulatedNoiseIsScaledToZero) {
  Scenario scenario = shipped("splam_table1.textproto");
  auto& config = std::get<SplamMissionConfig>(scenario.mission);
  config.steps = 20;
  config.planner.horizon = 3;
  const UnicycleModel motion(config.control_noise);
  // The largest gap between each recorded true pose and the noise-free propagation of the one
  // before it under the recorded control.
  auto largestDeviation = [&](double scale) {
    config.simulated_noise_scale = scale;
    const MissionRecord record = runSplamMission(config);
    const auto& robot = record.robots.front();
    double largest = 0.0;
    for (std::size_t k = 0; k + 1 < robot.poses.size(); ++k) {
      const PlanarPose from(robot.poses[k][0], robot.poses[k][1], robot.poses[k][2]);
      const PlanarPose to(robot.poses[k + 1][0], robot.poses[k + 1][1], robot.poses[k + 1][2]);
      const UnicycleControl control{robot.controls[k][0], robot.controls[k][1]};
      const PlanarPose expected =
          motion.propagate(from, control, config.step_seconds, Eigen::Vector2d::Zero());
      largest = std::max(largest, (expected - to).head<2>().norm());
    }
    EXPECT_FALSE(std::isnan(record.final_objective_value));
    return largest;
  };
  EXPECT_LT(largestDeviation(0.0), 1e-12);
  EXPECT_GT(largestDeviation(1.0), 1e-3);  // the realised noise, at the filter's level
}

}  // namespace
}  // namespace igmpc
