// SPDX-License-Identifier: Apache-2.0
#include "igmpc/scenario/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "igmpc/core/angles.h"

namespace igmpc {
namespace {

const std::string kScenarios = IGMPC_SCENARIOS_DIR;

/// A small valid geolocation scenario; tests change one thing in it.
const std::string kGeolocation = R"scenario(name: "small"
geolocation {
  step_seconds: 1
  steps: 10
  seed: 7
  robots {
    id: 0
    initial_pose { x: -100 y: -50 heading_deg: 90 roll_deg: 10 }
    altitude: 100
    speed: 25
    bank_limit_deg: 45
    roll_rate_limit_deg_per_step: 60
    camera { half_field_of_view_deg: 15 bearing_stddev_deg: 1 elevation_stddev_deg: 2 }
    roll_options_deg: [0, -30, 30]
    fixed_roll_deg: 15
  }
  robots {
    id: 1
    initial_pose { x: 100 y: 50 }
    altitude: 120
    roll_options_deg: [0, 20]
  }
  targets { id: 0 x: 0 y: 0 z: 0 }
  targets { id: 4 x: 30 y: 40 z: 2 known_at_start: false prior_stddev_horizontal: 12 }
  area { min_x: -500 min_y: -500 max_x: 500 max_y: 500 }
}
)scenario";

/// A small valid SPLAM scenario.
const std::string kSplam = R"scenario(name: "small_splam"
splam {
  robot {
    initial_pose { x: 10 y: 10 heading_deg: 90 }
    initial_pose_stddev { x: 0.01 y: 0.02 heading_deg: 0.5 }
    velocity: 0.5
    turn_rate_options_deg_per_s: [0, -20, 20]
    fixed_turn_rate_deg_per_s: 10
    control_noise { velocity_variance: 0.03 turn_rate_stddev_deg_per_s: 3 }
  }
  sensor { max_range: 5 half_field_of_view_deg: 22.5 range_stddev: 0.5 bearing_stddev_deg: 1 }
  features { id: 0 x: 5 y: 5 }
  features { id: 1 x: 15 y: 5 }
  area { min_x: 0 min_y: 0 max_x: 20 max_y: 20 }
}
)scenario";

/// `text` with the first `from` replaced by `to` (the test fails if `from` is absent).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test text lacks: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

/// The message parseScenario throws for `text` (named "test.textproto"), or "" if it loads.
std::string errorOf(const std::string& text) {
  try {
    parseScenario(text, "test.textproto");
  } catch (const ScenarioError& error) {
    return error.what();
  }
  return "";
}

TEST(Scenario, ShippedGeolocationPaperLoadsWithThePaperValues) {
  const Scenario scenario = loadScenario(kScenarios + "/geolocation_paper.textproto");
  ASSERT_TRUE(std::holds_alternative<GeolocationMissionConfig>(scenario.mission));
  const auto& mission = std::get<GeolocationMissionConfig>(scenario.mission);
  EXPECT_EQ(mission.name, "geolocation_paper");
  EXPECT_EQ(mission.steps, 50);
  ASSERT_EQ(mission.uavs.size(), 2u);
  ASSERT_EQ(mission.targets.size(), 3u);
  EXPECT_DOUBLE_EQ(mission.uavs[0].camera.half_field_of_view, degreesToRadians(15.0));
  EXPECT_DOUBLE_EQ(mission.uavs[1].initial_pose.altitude, 450.0);
  EXPECT_DOUBLE_EQ(mission.uavs[1].fixed_roll, degreesToRadians(-15.0));
  EXPECT_EQ(mission.planner.strategy, Strategy::kMpc);
  EXPECT_EQ(mission.planner.horizon, 5);
  EXPECT_FALSE(mission.planner.refine);
  ASSERT_EQ(mission.objective_schedule.size(), 1u);
  EXPECT_EQ(mission.objective_schedule[0].measure, Measure::kMinEigenvalue);
}

TEST(Scenario, ShippedSplamPaperLoadsWithThePaperValues) {
  const Scenario scenario = loadScenario(kScenarios + "/splam_paper.textproto");
  ASSERT_TRUE(std::holds_alternative<SplamMissionConfig>(scenario.mission));
  const auto& mission = std::get<SplamMissionConfig>(scenario.mission);
  EXPECT_EQ(mission.steps, 1000);
  EXPECT_DOUBLE_EQ(mission.step_seconds, 0.4);
  EXPECT_EQ(mission.features.size(), 20u);
  EXPECT_DOUBLE_EQ(mission.sensor.max_range, 5.0);
  EXPECT_DOUBLE_EQ(mission.sensor.half_field_of_view, degreesToRadians(22.5));
  EXPECT_EQ(mission.turn_rate_options.size(), 3u);
  EXPECT_EQ(mission.objective_schedule[0].measure, Measure::kTracePerRow);
  // The features keep clear of the start and inside [2, 18]^2, as the file promises.
  for (const SimulatedFeature& feature : mission.features) {
    EXPECT_GE((feature.position - mission.initial_pose.head<2>()).norm(), 1.5);
    EXPECT_GE(feature.position.minCoeff(), 2.0);
    EXPECT_LE(feature.position.maxCoeff(), 18.0);
  }
}

TEST(Scenario, ShippedSplamTable1HasAnUnlimitedSensor) {
  const Scenario scenario = loadScenario(kScenarios + "/splam_table1.textproto");
  const auto& mission = std::get<SplamMissionConfig>(scenario.mission);
  EXPECT_TRUE(std::isinf(mission.sensor.max_range));
  EXPECT_GE(mission.sensor.half_field_of_view, kPi);
  EXPECT_EQ(mission.turn_rate_options.size(), 3u);
}

TEST(Scenario, AnglesInDegreesBecomeRadians) {
  const Scenario scenario = parseScenario(kGeolocation, "test.textproto");
  const auto& uav = std::get<GeolocationMissionConfig>(scenario.mission).uavs[0];
  EXPECT_DOUBLE_EQ(uav.initial_pose.heading, kPi / 2);
  EXPECT_DOUBLE_EQ(uav.initial_pose.roll, degreesToRadians(10.0));
  EXPECT_DOUBLE_EQ(uav.model.bank_limit, kPi / 4);
  EXPECT_DOUBLE_EQ(uav.model.roll_rate_limit, kPi / 3);
  EXPECT_DOUBLE_EQ(uav.camera.half_field_of_view, kPi / 12);
  EXPECT_DOUBLE_EQ(uav.camera.bearing_stddev, kPi / 180);
  EXPECT_DOUBLE_EQ(uav.camera.elevation_stddev, kPi / 90);
  ASSERT_EQ(uav.roll_options.size(), 3u);
  EXPECT_DOUBLE_EQ(uav.roll_options[0], 0.0);
  EXPECT_DOUBLE_EQ(uav.roll_options[1], -kPi / 6);
  EXPECT_DOUBLE_EQ(uav.roll_options[2], kPi / 6);
  EXPECT_DOUBLE_EQ(uav.fixed_roll, kPi / 12);

  const Scenario splam = parseScenario(kSplam, "test.textproto");
  const auto& mission = std::get<SplamMissionConfig>(splam.mission);
  EXPECT_DOUBLE_EQ(mission.initial_pose(2), kPi / 2);
  EXPECT_DOUBLE_EQ(mission.turn_rate_options[2], degreesToRadians(20.0));
  EXPECT_DOUBLE_EQ(mission.fixed_turn_rate, degreesToRadians(10.0));
  EXPECT_DOUBLE_EQ(mission.sensor.half_field_of_view, kPi / 8);
  EXPECT_DOUBLE_EQ(mission.sensor.bearing_stddev, kPi / 180);
  // Stddevs become a diagonal covariance; the turn-rate noise is squared after conversion.
  EXPECT_DOUBLE_EQ(mission.initial_covariance(0, 0), 0.01 * 0.01);
  EXPECT_DOUBLE_EQ(mission.initial_covariance(1, 1), 0.02 * 0.02);
  EXPECT_DOUBLE_EQ(mission.initial_covariance(2, 2), std::pow(degreesToRadians(0.5), 2));
  EXPECT_DOUBLE_EQ(mission.initial_covariance(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(mission.control_noise(0, 0), 0.03);
  EXPECT_DOUBLE_EQ(mission.control_noise(1, 1), std::pow(degreesToRadians(3.0), 2));
}

TEST(Scenario, UnsetFieldsKeepTheCoreDefaults) {
  const Scenario scenario = parseScenario(kGeolocation, "test.textproto");
  const auto& mission = std::get<GeolocationMissionConfig>(scenario.mission);
  const GeolocationUavConfig& plain = mission.uavs[1];
  EXPECT_DOUBLE_EQ(plain.model.speed, UavParameters{}.speed);
  EXPECT_DOUBLE_EQ(plain.model.bank_limit, UavParameters{}.bank_limit);
  EXPECT_TRUE(std::isinf(plain.model.roll_rate_limit));
  EXPECT_DOUBLE_EQ(plain.camera.half_field_of_view, CameraParameters{}.half_field_of_view);
  EXPECT_TRUE(mission.targets[0].known_at_start);
  EXPECT_FALSE(mission.targets[1].known_at_start);
  EXPECT_DOUBLE_EQ(mission.targets[1].prior_stddev_horizontal, 12.0);
  EXPECT_DOUBLE_EQ(mission.targets[1].prior_stddev_vertical,
                   GeolocationTargetConfig{}.prior_stddev_vertical);
  EXPECT_EQ(mission.targets[1].id, TargetId(4));
  EXPECT_EQ(mission.arc_samples, GeolocationMissionConfig{}.arc_samples);
  EXPECT_EQ(mission.planner.strategy, Strategy::kMpc);
  ASSERT_EQ(mission.objective_schedule.size(), 1u);
  EXPECT_EQ(mission.objective_schedule[0].measure, Measure::kMinEigenvalue);
  EXPECT_EQ(mission.seed, 7u);
}

TEST(Scenario, TeamSearchAndTieBreakDefaultToAutoAndOnAndCanBeSet) {
  const auto planner = [](const std::string& text) {
    return std::get<GeolocationMissionConfig>(parseScenario(text, "test.textproto").mission)
        .planner;
  };
  const PlannerSettings defaults = planner(kGeolocation);
  EXPECT_EQ(defaults.team_search, TeamSearch::kAuto);
  EXPECT_TRUE(defaults.tie_break);
  const PlannerSettings set = planner(replaced(
      kGeolocation, "  area {", "  planner { team_search: \"exact\" tie_break: false }\n  area {"));
  EXPECT_EQ(set.team_search, TeamSearch::kExact);
  EXPECT_FALSE(set.tie_break);
  EXPECT_EQ(errorOf(replaced(kGeolocation, "  area {",
                             "  planner { team_search: \"clever\" }\n  area {")),
            "test.textproto: geolocation.planner.team_search: must be exact, coordinate_descent "
            "or auto, got \"clever\"");
}

TEST(Scenario, LongTermRewardIsOffByDefaultAndOnWhenPresent) {
  const auto planner = [](const std::string& text) {
    return std::get<GeolocationMissionConfig>(parseScenario(text, "test.textproto").mission)
        .planner;
  };
  const auto with = [](const std::string& block) {
    return replaced(kGeolocation, "  area {", "  planner { " + block + " }\n  area {");
  };
  EXPECT_FALSE(planner(kGeolocation).long_term_reward.enabled);
  const PlannerSettings defaults = planner(with("long_term_reward {}"));
  EXPECT_TRUE(defaults.long_term_reward.enabled);
  EXPECT_EQ(defaults.long_term_reward.discount, LongTermRewardSettings{}.discount);
  const PlannerSettings set = planner(with("long_term_reward { discount: 0.75 }"));
  EXPECT_TRUE(set.long_term_reward.enabled);
  EXPECT_EQ(set.long_term_reward.discount, 0.75);
  EXPECT_EQ(errorOf(with("long_term_reward { discount: 1 }")),
            "test.textproto: geolocation.planner.long_term_reward.discount: must be in (0, 1), "
            "got 1");
  EXPECT_EQ(errorOf(with("long_term_reward { discount: 0 }")),
            "test.textproto: geolocation.planner.long_term_reward.discount: must be in (0, 1), "
            "got 0");
  EXPECT_EQ(errorOf(with("long_term_reward { weight: 2 }")).find("test.textproto:"), 0u);
  EXPECT_EQ(errorOf(with("team_search: \"coordinate_descent\" long_term_reward {}")),
            "test.textproto: geolocation.planner.long_term_reward: needs team_search exact or "
            "auto (coordinate descent does not rank by it), got \"coordinate_descent\"");
  EXPECT_EQ(errorOf(replaced(kSplam, "  area {", "  planner { long_term_reward {} }\n  area {")),
            "test.textproto: splam.planner.long_term_reward: must be absent (only geolocation "
            "plans have a long-term reward)");
}

TEST(Scenario, ObjectiveScheduleKeepsItsPhasesInOrder) {
  const Scenario scenario = parseScenario(
      replaced(kGeolocation, "  area {",
               "  objective_schedule { from_step: 0 measure: \"trace\" }\n"
               "  objective_schedule { from_step: 20 measure: \"log_det\" }\n  area {"),
      "test.textproto");
  const auto& schedule = std::get<GeolocationMissionConfig>(scenario.mission).objective_schedule;
  ASSERT_EQ(schedule.size(), 2u);
  EXPECT_EQ(schedule[0].measure, Measure::kTrace);
  EXPECT_EQ(schedule[1].from_step, 20);
  EXPECT_EQ(schedule[1].measure, Measure::kLogDeterminant);
}

// --- One test per class of error, each with its exact message. ---------------------------------

TEST(ScenarioError, SyntaxErrorGivesOneBasedLineAndColumn) {
  EXPECT_EQ(errorOf("name: \"x\"\ngeolocation {\n  steps: ten\n}\n"),
            "test.textproto:3:10: Expected integer, got: ten");
}

// Positions are the parser's own (the token after the offending name), made 1-based.
TEST(ScenarioError, UnknownFieldIsAnErrorWithItsPosition) {
  EXPECT_EQ(errorOf(replaced(kGeolocation, "    speed: 25", "    colour: 25")),
            "test.textproto:10:11: Message type \"igmpc.proto.Uav\" has no field named "
            "\"colour\".");
}

TEST(ScenarioError, NanIsRejected) {
  EXPECT_EQ(errorOf(replaced(kGeolocation, "speed: 25", "speed: nan")),
            "test.textproto: geolocation.robots[0].speed: must be a finite number, got nan");
}

TEST(ScenarioError, InfinityIsRejected) {
  EXPECT_EQ(errorOf(replaced(kGeolocation, "targets { id: 0 x: 0", "targets { id: 0 x: -inf")),
            "test.textproto: geolocation.targets[0].x: must be a finite number, got -inf");
}

TEST(ScenarioError, OutOfRangeNamesTheFieldAndTheValue) {
  EXPECT_EQ(errorOf(replaced(kGeolocation, "roll_options_deg: [0, 20]",
                             "roll_options_deg: [0, 20] bank_limit_deg: 120")),
            "test.textproto: geolocation.robots[1].bank_limit_deg: must be in (0, 90), got 120");
}

TEST(ScenarioError, DuplicateIdNamesTheFirstHolder) {
  EXPECT_EQ(errorOf(replaced(kGeolocation, "targets { id: 4", "targets { id: 0")),
            "test.textproto: geolocation.targets[1].id: must be unique (geolocation.targets[0] "
            "has it too), got 0");
}

TEST(ScenarioError, EmptyListIsRejected) {
  EXPECT_EQ(errorOf(replaced(kSplam, "turn_rate_options_deg_per_s: [0, -20, 20]", "")),
            "test.textproto: splam.robot.turn_rate_options_deg_per_s: must list at least one "
            "option, got none");
}

TEST(ScenarioError, RollOptionBeyondTheBankLimitIsRejected) {
  EXPECT_EQ(errorOf(replaced(kGeolocation, "[0, -30, 30]", "[0, -30, 50]")),
            "test.textproto: geolocation.robots[0].roll_options_deg[2]: must be in [-45, 45] "
            "(the bank limit), got 50");
}

TEST(ScenarioError, RobotOutsideTheWorkingAreaIsRejected) {
  EXPECT_EQ(errorOf(replaced(kGeolocation, "initial_pose { x: 100 y: 50 }",
                             "initial_pose { x: 600 y: 50 }")),
            "test.textproto: geolocation.robots[1].initial_pose: must be inside the working area "
            "[-500, 500] x [-500, 500], got (600, 50)");
}

TEST(ScenarioError, ScheduleMustStartAtStepZero) {
  EXPECT_EQ(errorOf(replaced(kGeolocation, "  area {",
                             "  objective_schedule { from_step: 3 measure: \"trace\" }\n  area {")),
            "test.textproto: geolocation.objective_schedule[0].from_step: must be 0 (the schedule "
            "starts at step 0), got 3");
}

TEST(ScenarioError, ScheduleMustBeSorted) {
  EXPECT_EQ(errorOf(replaced(kGeolocation, "  area {",
                             "  objective_schedule { from_step: 0 measure: \"trace\" }\n"
                             "  objective_schedule { from_step: 0 measure: \"min_eig\" }\n"
                             "  area {")),
            "test.textproto: geolocation.objective_schedule[1].from_step: must be > 0 (phases "
            "sorted by from_step), got 0");
}

TEST(ScenarioError, MissingMissionIsRejected) {
  EXPECT_EQ(errorOf("name: \"nothing\"\n"),
            "test.textproto: mission: must be one of geolocation { ... } or splam { ... }, got "
            "neither");
}

TEST(ScenarioError, TwoMissionsAreASyntaxError) {
  EXPECT_EQ(errorOf("name: \"both\"\ngeolocation {}\nsplam {}\n"),
            "test.textproto:3:7: Field \"splam\" is specified along with field \"geolocation\", "
            "another member of oneof \"mission\".");
}

TEST(ScenarioError, MissingFileSaysWhy) {
  try {
    loadScenario("/nonexistent/scenario.textproto");
    FAIL() << "loadScenario accepted a missing file";
  } catch (const ScenarioError& error) {
    EXPECT_STREQ(error.what(),
                 "/nonexistent/scenario.textproto: cannot open: No such file or directory");
  }
}

TEST(ScenarioError, PlannerSettingsAreValidated) {
  EXPECT_EQ(errorOf(replaced(kGeolocation, "  area {", "  planner { horizon: 13 }\n  area {")),
            "test.textproto: geolocation.planner.horizon: must be in [1, 12], got 13");
  EXPECT_EQ(
      errorOf(replaced(kGeolocation, "  area {", "  planner { strategy: \"clever\" }\n  area {")),
      "test.textproto: geolocation.planner.strategy: must be mpc, greedy, fixed or random, "
      "got \"clever\"");
}

TEST(ScenarioError, SplamCannotBeRefined) {
  EXPECT_EQ(errorOf(replaced(kSplam, "  area {", "  planner { refine: \"ipopt\" }\n  area {")),
            "test.textproto: splam.planner.refine: must be none (only geolocation plans can be "
            "refined), got \"ipopt\"");
}

TEST(ScenarioError, UnlimitedSensorTakesNoLimits) {
  EXPECT_EQ(
      errorOf(replaced(kSplam, "sensor { max_range: 5", "sensor { unlimited: true max_range: 5")),
      "test.textproto: splam.sensor.max_range: must not be set when unlimited is true, got "
      "5");
}

TEST(ScenarioError, UavsMustFlyAtDifferentAltitudes) {
  EXPECT_EQ(errorOf(replaced(kGeolocation, "altitude: 120", "altitude: 100")),
            "test.textproto: geolocation.robots[1].altitude: must differ from "
            "geolocation.robots[0].altitude (UAVs are separated by altitude; the planner does not "
            "avoid collisions), got 100");
}

TEST(ScenarioError, QuotedValuesAreEscapedSoTheMessageStaysOneLine) {
  EXPECT_EQ(errorOf("name: \"two\\nlines\"\nsplam {}\n"),
            "test.textproto: name: must use only letters, digits, '-', '_' and '.' (it names the "
            "run's output folder), got \"two\\nlines\"");
}

TEST(ScenarioError, ErrorMessagesAreOneLine) {
  for (const std::string& text :
       {errorOf("name: \"x\"\ngeolocation {\n  steps: ten\n}\n"), errorOf("name: \"nothing\"\n"),
        errorOf(replaced(kGeolocation, "speed: 25", "speed: nan"))}) {
    EXPECT_FALSE(text.empty());
    EXPECT_EQ(text.find('\n'), std::string::npos) << text;
  }
}

TEST(ScenarioFleetBounds, NameOfSixtyFourCharactersLoadsAndSixtyFiveDoNot) {
  const std::string name64(64, 'n');
  EXPECT_EQ(errorOf(replaced(kGeolocation, "name: \"small\"", "name: \"" + name64 + "\"")), "");
  EXPECT_EQ(errorOf(replaced(kGeolocation, "name: \"small\"", "name: \"" + name64 + "n\"")),
            "test.textproto: name: must have at most 64 characters (every heartbeat of the fleet "
            "carries it), got 65");
}

TEST(ScenarioFleetBounds, TwoHundredFiftySixFeaturesLoadAndOneMoreDoesNot) {
  std::string features;
  for (int i = 0; i < 256; ++i) {
    features += "  features { id: " + std::to_string(i) + " x: " + std::to_string(1 + i % 18) +
                " y: " + std::to_string(1 + i / 18) + " }\n";
  }
  const std::string from = "  features { id: 0 x: 5 y: 5 }\n  features { id: 1 x: 15 y: 5 }\n";
  EXPECT_EQ(errorOf(replaced(kSplam, from, features)), "");
  EXPECT_EQ(errorOf(replaced(kSplam, from, features + "  features { id: 256 x: 2 y: 2 }\n")),
            "test.textproto: splam.features: must list at most 256 (what one sample of the fleet "
            "carries), got 257");
}

TEST(ScenarioFleetBounds, EveryArcSampleCountTheLoaderAcceptsRuns) {
  for (const int samples : {1, 64}) {
    const Scenario scenario =
        parseScenario(replaced(kGeolocation, "  area {",
                               "  arc_samples: " + std::to_string(samples) + "\n  area {"),
                      "test.textproto");
    GeolocationMissionConfig config = std::get<GeolocationMissionConfig>(scenario.mission);
    config.steps = 2;
    EXPECT_EQ(runGeolocationMission(config).steps, 2) << samples;
  }
  EXPECT_EQ(errorOf(replaced(kGeolocation, "  area {", "  arc_samples: 65\n  area {")),
            "test.textproto: geolocation.arc_samples: must be in [1, 64], got 65");
}

TEST(ScenarioRanges, TheBoundsThemselvesLoadAndBeyondThemNothingDoes) {
  // (field as in kGeolocation or kSplam, value at the bound, value beyond it, the message's end)
  struct Case {
    const std::string* text;
    std::string from, at_bound, beyond, message;
  };
  const std::vector<Case> cases{
      {&kGeolocation, "bearing_stddev_deg: 1", "bearing_stddev_deg: 0.0001",
       "bearing_stddev_deg: 1e-300",
       "geolocation.robots[0].camera.bearing_stddev_deg: must be in [1e-04, 90] (a measured "
       "angle's standard deviation), got 1e-300"},
      {&kGeolocation, "elevation_stddev_deg: 2", "elevation_stddev_deg: 90",
       "elevation_stddev_deg: 90.5",
       "geolocation.robots[0].camera.elevation_stddev_deg: must be in [1e-04, 90] (a measured "
       "angle's standard deviation), got 90.5"},
      {&kGeolocation, "altitude: 120", "altitude: 10000000", "altitude: 1e308",
       "geolocation.robots[1].altitude: must be in [-1e+07, 1e+07] (metres of the flat ENU "
       "frame), got 1e+308"},
      {&kGeolocation, "prior_stddev_horizontal: 12", "prior_stddev_horizontal: 0.001",
       "prior_stddev_horizontal: 1e-9",
       "geolocation.targets[1].prior_stddev_horizontal: must be in [0.001, 1e+07] (a standard "
       "deviation in metres), got 1e-09"},
      {&kGeolocation, "prior_stddev_horizontal: 12", "prior_stddev_horizontal: 1000000",
       "prior_stddev_horizontal: 1000001",
       "geolocation.targets[1]: prior_stddev_horizontal / prior_stddev_vertical must be in "
       "[1e-05, 1e+05] (the information matrix's smallest eigenvalue keeps its digits), got "
       "1000001 / 10"},
      {&kGeolocation, "heading_deg: 90", "heading_deg: -1000000", "heading_deg: 1e308",
       "geolocation.robots[0].initial_pose.heading_deg: must be in [-1e+06, 1e+06] (degrees, "
       "wrapped to (-180, 180]), got 1e+308"},
      {&kGeolocation, "speed: 25", "speed: 1000", "speed: 1e308",
       "geolocation.robots[0].speed: must be in (0, 1000] (metres per second), got 1e+308"},
      {&kGeolocation, "step_seconds: 1", "step_seconds: 10000", "step_seconds: 1e308",
       "geolocation.step_seconds: must be in (0, 10000] (seconds a control is held), got 1e+308"},
      {&kSplam, "turn_rate_options_deg_per_s: [0, -20, 20]",
       "turn_rate_options_deg_per_s: [0, -450, 450]",
       "turn_rate_options_deg_per_s: [0, -20, 1e308]",
       "splam.robot.turn_rate_options_deg_per_s[2]: must be in [-450, 450] (half a turn in a "
       "step of 0.4 s), got 1e+308"},
      {&kSplam, "fixed_turn_rate_deg_per_s: 10", "fixed_turn_rate_deg_per_s: -450",
       "fixed_turn_rate_deg_per_s: 451",
       "splam.robot.fixed_turn_rate_deg_per_s: must be in [-450, 450] (half a turn in a step of "
       "0.4 s), got 451"},
      {&kSplam, "turn_rate_stddev_deg_per_s: 3", "turn_rate_stddev_deg_per_s: 450",
       "turn_rate_stddev_deg_per_s: 1e308",
       "splam.robot.control_noise.turn_rate_stddev_deg_per_s: must be in [0, 450] (half a turn "
       "in a step of 0.4 s), got 1e+308"},
      {&kSplam, "heading_deg: 0.5", "heading_deg: 180", "heading_deg: 1e9",
       "splam.robot.initial_pose_stddev.heading_deg: must be in [0, 180] (at most half a turn), "
       "got 1e+09"},
      {&kSplam, "range_stddev: 0.5", "range_stddev: 10000000", "range_stddev: 1e308",
       "splam.sensor.range_stddev: must be in [0.001, 1e+07] (a standard deviation in metres), "
       "got 1e+308"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(errorOf(replaced(*c.text, c.from, c.at_bound)), "") << c.at_bound;
    EXPECT_EQ(errorOf(replaced(*c.text, c.from, c.beyond)), "test.textproto: " + c.message);
  }
}

TEST(ScenarioRanges, TheGroundPlaneOfTargetsUnknownAtStartLiesBelowEveryUav) {
  // kGeolocation's target 4 is unknown at start; its UAVs fly at 100 and 120 m.
  EXPECT_EQ(errorOf(replaced(kGeolocation, "  area {",
                             "  initialisation { ground_height: 99 }\n  area {")),
            "");
  EXPECT_EQ(errorOf(replaced(kGeolocation, "  area {",
                             "  initialisation { ground_height: 100 }\n  area {")),
            "test.textproto: geolocation.initialisation.ground_height: must be below every UAV (a "
            "target unknown at start is placed where its first ray meets it; "
            "geolocation.robots[0].altitude is 100), got 100");
}

}  // namespace
}  // namespace igmpc
