// SPDX-License-Identifier: Apache-2.0
#include "igmpc/scenario/scenario_overrides.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace igmpc {
namespace {

const std::string kScenarioDirectory = IGMPC_SCENARIOS_DIR;

std::string errorOf(const Scenario& scenario, const ScenarioOverrides& overrides) {
  try {
    applyOverrides(scenario, overrides);
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "";
}

TEST(ScenarioOverrides, FlagsReplaceTheScenarioValues) {
  const Scenario scenario = loadScenario(kScenarioDirectory + "/geolocation_paper.textproto");
  ScenarioOverrides overrides;
  overrides.strategy = Strategy::kGreedy;
  overrides.horizon = 3;
  overrides.max_doublings = 5;
  overrides.steps = 7;
  overrides.seed = 99;
  overrides.refine = true;
  const auto mission =
      std::get<GeolocationMissionConfig>(applyOverrides(scenario, overrides).mission);
  EXPECT_EQ(mission.planner.strategy, Strategy::kGreedy);
  EXPECT_EQ(mission.planner.horizon, 3);
  EXPECT_EQ(mission.planner.max_doublings, 5);
  EXPECT_EQ(mission.steps, 7);
  EXPECT_EQ(mission.seed, 99u);
  EXPECT_TRUE(mission.planner.refine);
}

TEST(ScenarioOverrides, NoOverridesChangeNothing) {
  const Scenario scenario = loadScenario(kScenarioDirectory + "/splam_paper.textproto");
  const auto before = std::get<SplamMissionConfig>(scenario.mission);
  const auto after = std::get<SplamMissionConfig>(applyOverrides(scenario, {}).mission);
  EXPECT_EQ(after.steps, before.steps);
  EXPECT_EQ(after.seed, before.seed);
  EXPECT_EQ(after.turn_rate_options, before.turn_rate_options);
  EXPECT_EQ(after.planner.horizon, before.planner.horizon);
}

TEST(ScenarioOverrides, OptionsKeepTheFirstKInFileOrder) {
  const Scenario scenario = loadScenario(kScenarioDirectory + "/geolocation_paper.textproto");
  ScenarioOverrides overrides;
  overrides.options = 2;
  const auto original = std::get<GeolocationMissionConfig>(scenario.mission);
  const auto mission =
      std::get<GeolocationMissionConfig>(applyOverrides(scenario, overrides).mission);
  for (std::size_t i = 0; i < mission.uavs.size(); ++i) {
    ASSERT_EQ(mission.uavs[i].roll_options.size(), 2u);
    EXPECT_EQ(mission.uavs[i].roll_options[0], original.uavs[i].roll_options[0]);
    EXPECT_EQ(mission.uavs[i].roll_options[1], original.uavs[i].roll_options[1]);
  }
  // The input is left as it was.
  EXPECT_EQ(std::get<GeolocationMissionConfig>(scenario.mission).uavs[0].roll_options.size(), 3u);
}

TEST(ScenarioOverrides, OptionsBeyondARobotsCountAreAnError) {
  const Scenario scenario = loadScenario(kScenarioDirectory + "/splam_paper.textproto");
  ScenarioOverrides overrides;
  overrides.options = 5;
  EXPECT_EQ(errorOf(scenario, overrides),
            kScenarioDirectory +
                "/splam_paper.textproto: --options: must be in [1, 3] (the options of "
                "splam.robot), got 5");
}

TEST(ScenarioOverrides, BadHorizonStepsAndRefineAreErrors) {
  const Scenario splam = loadScenario(kScenarioDirectory + "/splam_paper.textproto");
  ScenarioOverrides horizon;
  horizon.horizon = 0;
  EXPECT_EQ(errorOf(splam, horizon),
            kScenarioDirectory + "/splam_paper.textproto: --horizon: must be in [1, 12], got 0");
  ScenarioOverrides doublings;
  doublings.max_doublings = 9;
  EXPECT_EQ(
      errorOf(splam, doublings),
      kScenarioDirectory + "/splam_paper.textproto: --max-doublings: must be in [0, 8], got 9");
  ScenarioOverrides steps;
  steps.steps = 0;
  EXPECT_EQ(errorOf(splam, steps),
            kScenarioDirectory + "/splam_paper.textproto: --steps: must be >= 1, got 0");
  ScenarioOverrides refine;
  refine.refine = true;
  EXPECT_EQ(errorOf(splam, refine),
            kScenarioDirectory +
                "/splam_paper.textproto: --refine: must be none (only geolocation plans can be "
                "refined), got ipopt");
}

TEST(SeedFlag, TakesDecimalNumbersUpToTwoToTheSixtyFourMinusOne) {
  for (const auto& [given, read] : std::vector<std::pair<std::string, std::string>>{
           {"0", "0"},
           {"7", "7"},
           {"18446744073709551615", "18446744073709551615"},
           {"010", "10"},
           {"000", "0"}}) {
    std::string text = given;
    EXPECT_EQ(checkSeedFlag(text), "") << given;
    EXPECT_EQ(text, read) << given;
  }
}

TEST(SeedFlag, RefusesWhatTheFlagParserWouldHaveWrapped) {
  for (const char* given :
       {"-1", "18446744073709551616", "12345678901234567890123", "0x10", "1e3", "", " 7", "+7"}) {
    std::string text = given;
    EXPECT_EQ(checkSeedFlag(text),
              "must be a whole number in [0, 18446744073709551615], got " + std::string(given));
  }
}

}  // namespace
}  // namespace igmpc
