// SPDX-License-Identifier: Apache-2.0
// GeolocationPlanner: the fallback flown when no plan exists (for example after an estimate
// update has moved a no-go zone next to a UAV), and the tie-break that keeps the last plan.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "igmpc/core/angles.h"
#include "igmpc/planning/geolocation_planner.h"

namespace igmpc {
namespace {

constexpr double kSafetyDistance = 40.0;

GeolocationPlannerConfig oneUavConfig() {
  UavParameters parameters;
  parameters.speed = 30.0;
  parameters.bank_limit = degreesToRadians(45.0);
  parameters.roll_rate_limit = degreesToRadians(60.0);
  GeolocationPlannerConfig config;
  config.uavs.push_back({UavModel(parameters),
                         BearingElevationCamera(CameraParameters()),
                         {0.0, degreesToRadians(-30.0), degreesToRadians(30.0)}});
  config.fixed_rolls = {0.0};
  config.area.min_corner = Eigen::Vector2d(-1000.0, -1000.0);
  config.area.max_corner = Eigen::Vector2d(1000.0, 1000.0);
  config.safety_distance = kSafetyDistance;
  config.step_seconds = 1.5;
  config.arc_samples = 4;
  return config;
}

/// One target known to 1 mm at `position`: its zone is a circle of about kSafetyDistance.
GeolocationBelief targetAt(const Eigen::Vector2d& position) {
  TargetBelief target;
  target.id = TargetId(0);
  target.estimate = Eigen::Vector3d(position.x(), position.y(), 0.0);
  target.information = Eigen::Matrix3d::Identity() * 1e6;
  GeolocationBelief belief;
  belief.insert(target);
  return belief;
}

/// Every roll command from -bank limit to +bank limit in `count` equal steps.
std::vector<double> rollSweep(const GeolocationPlannerConfig& config, int count) {
  const double limit = config.uavs[0].model.parameters().bank_limit;
  std::vector<double> rolls;
  for (int k = 0; k < count; ++k) rolls.push_back(-limit + 2.0 * limit * k / (count - 1));
  return rolls;
}

TEST(TeamSearch, AutoSearchesExactlyUpToTenUavsWithThreeOptionsAndByCoordinateDescentBeyond) {
  GeolocationPlannerConfig config = oneUavConfig();
  for (int i = 1; i < 10; ++i) {
    config.uavs.push_back(config.uavs.front());
    config.fixed_rolls.push_back(0.0);
  }
  ASSERT_EQ(config.settings.team_search, TeamSearch::kAuto);               // the default
  EXPECT_EQ(GeolocationPlanner(config).teamSearch(), TeamSearch::kExact);  // 3^10 joint options
  config.uavs.push_back(config.uavs.front());
  config.fixed_rolls.push_back(0.0);
  EXPECT_EQ(GeolocationPlanner(config).teamSearch(), TeamSearch::kCoordinateDescent);  // 3^11
  config.settings.team_search = TeamSearch::kExact;  // asked for: kept
  EXPECT_EQ(GeolocationPlanner(config).teamSearch(), TeamSearch::kExact);
  EXPECT_EQ(parseTeamSearch("auto"), TeamSearch::kAuto);
  EXPECT_EQ(teamSearchName(TeamSearch::kAuto), "auto");
}

TEST(SafeFallback, BanksHarderThanItsOptionsRatherThanEnterAZone) {
  const GeolocationPlannerConfig config = oneUavConfig();
  const GeolocationPlanner planner(config);
  // The UAV flies along +x; the zone's edge lies 2 m short of where a level step ends, so the
  // 30 degree options end 6 m to the side, 1 m inside; a 45 degree bank ends 11 m aside, outside.
  const UavPose pose{0.0, 0.0, 400.0, 0.0, 0.0};
  const GeolocationBelief belief = targetAt({45.0 - 2.0 + kSafetyDistance, 0.0});
  for (double option : config.uavs[0].roll_options) {
    ASSERT_FALSE(planner.feasibleStep({pose}, belief, {option})) << "option " << option;
  }
  const std::vector<double> fallback = planner.safeFallback({pose}, belief).controls.front();
  EXPECT_TRUE(planner.feasibleStep({pose}, belief, fallback));
  EXPECT_GT(std::abs(fallback[0]), degreesToRadians(30.0));
  EXPECT_LE(std::abs(fallback[0]), config.uavs[0].model.parameters().bank_limit);
}

TEST(SafeFallback, IsFeasibleWheneverAnyAdmissibleRollIs) {
  // Brute force on a grid 4 times finer than the fallback's own: random zones ahead of the UAV.
  const GeolocationPlannerConfig config = oneUavConfig();
  const GeolocationPlanner planner(config);
  const std::vector<double> fine = rollSweep(config, 97);
  std::mt19937_64 random(2026);
  std::uniform_real_distribution<double> ahead(40.0, 110.0);
  std::uniform_real_distribution<double> aside(-60.0, 60.0);
  std::uniform_real_distribution<double> roll(-0.5, 0.5);
  int some_roll_feasible = 0;
  int no_option_feasible = 0;
  for (int instance = 0; instance < 400; ++instance) {
    const UavPose pose{0.0, 0.0, 400.0, 0.0, roll(random)};
    const GeolocationBelief belief = targetAt({ahead(random), aside(random)});
    bool any = false;
    for (double command : fine) any = any || planner.feasibleStep({pose}, belief, {command});
    if (!any) continue;
    ++some_roll_feasible;
    bool option_feasible = false;
    for (double option : config.uavs[0].roll_options) {
      option_feasible = option_feasible || planner.feasibleStep({pose}, belief, {option});
    }
    no_option_feasible += option_feasible ? 0 : 1;
    EXPECT_TRUE(
        planner.feasibleStep({pose}, belief, planner.safeFallback({pose}, belief).controls.front()))
        << "instance " << instance;
  }
  // The instances exercise both paths: an option suffices, and only a harder bank does.
  EXPECT_GT(some_roll_feasible, 200);
  EXPECT_GT(no_option_feasible, 10);
}

/// A UAV of the stress run near the working area's edge, at the step a zone had just moved or
/// appeared over it or across its path (the zone held where it was then).
struct JumpedZoneCase {
  const char* run;
  double speed, bank_limit_deg, roll_rate_limit_deg, step_seconds;
  std::vector<double> options_deg;
  Eigen::Vector2d area_half;
  UavPose pose;
  Eigen::Vector2d zone_centre;
  double zone_radius;
};

std::vector<JumpedZoneCase> jumpedZoneCases() {
  const double deg = kPi / 180.0;
  return {
      // Inside by 28.5 m, heading towards the zone's centre with the east edge 89 m ahead: the
      // steady way out (turn left) leads out of the area 2 steps later.
      {.run = "Run23Step56",
       .speed = 38.87011271,
       .bank_limit_deg = 26.10398409,
       .roll_rate_limit_deg = 34.56970873,
       .step_seconds = 1.593634515,
       .options_deg = {0.0, -22.13242982, 22.13242982},
       .area_half = {1460.393935, 1018.8087},
       .pose = {1371.2645, 568.0304, 300.0, -51.0029 * deg, -22.132430 * deg},
       .zone_centre = {1382.8, 538.8},
       .zone_radius = 60.0},
      // Inside by 0.1 m, 30 m from the west edge: only the hard left turn leads steadily out.
      {.run = "Run535Step51",
       .speed = 35.14970962,
       .bank_limit_deg = 25.90893023,
       .roll_rate_limit_deg = 43.97760018,
       .step_seconds = 1.74611314,
       .options_deg = {0.0, -22.574503, 22.574503, -11.2872515, 11.2872515},
       .area_half = {807.4817262, 832.8223495},
       .pose = {-777.8263, 305.6680, 300.0, 99.0354 * deg, 25.908930 * deg},
       .zone_centre = {-738.6, 321.7},
       .zone_radius = 42.5},
      // A new target's zone 9 m ahead that every admissible roll enters, 134 m from the south edge
      // with a roll rate of 9 degrees a step: which entry leaves a way back out matters.
      {.run = "Run1488Step18",
       .speed = 25.35477685,
       .bank_limit_deg = 21.09709138,
       .roll_rate_limit_deg = 9.18583716,
       .step_seconds = 1.857586759,
       .options_deg = {0.0, -10.90394032, 10.90394032, -5.451970161, 5.451970161},
       .area_half = {1306.283364, 715.8765121},
       .pose = {-28.8362, -581.2767, 300.0, -62.0146 * deg, 0.0},
       .zone_centre = {-2.1, -606.5},
       .zone_radius = 27.3},
  };
}

class JumpedZone : public ::testing::TestWithParam<JumpedZoneCase> {};

TEST_P(JumpedZone, TheUavLeavesItWithoutLeavingTheArea) {
  constexpr int kSteps = 40;
  constexpr int kSamples = 64;  // per step, against the planner's 4
  const JumpedZoneCase& c = GetParam();
  UavParameters parameters;
  parameters.speed = c.speed;
  parameters.bank_limit = degreesToRadians(c.bank_limit_deg);
  parameters.roll_rate_limit = degreesToRadians(c.roll_rate_limit_deg);
  GeolocationPlannerConfig config;
  std::vector<double> options;
  for (double option : c.options_deg) options.push_back(degreesToRadians(option));
  config.uavs.push_back(
      {UavModel(parameters), BearingElevationCamera(CameraParameters()), options});
  config.fixed_rolls = {0.0};
  config.area.min_corner = -c.area_half;
  config.area.max_corner = c.area_half;
  config.safety_distance = c.zone_radius;  // a target known to 1 mm: the zone is this radius
  config.zone_shift_sigmas = 0.0;
  config.step_seconds = c.step_seconds;
  config.settings.horizon = 3;
  const GeolocationPlanner planner(config);
  const GeolocationBelief belief = targetAt(c.zone_centre);
  const NoGoZone zone = planner.safeRegion(belief).zones().front();
  const UavModel& model = config.uavs[0].model;
  auto distance = [&](const UavPose& at) {
    return (Eigen::Vector2d(at.x, at.y) - zone.centre).norm();
  };
  UavPose pose = c.pose;
  // Whether a step of `roll` from `from` stays clear of the zone (sampled finely).
  auto clearOf = [&](const UavPose& from, double roll) {
    for (int s = 1; s <= kSamples; ++s) {
      const UavPose at = model.propagate(from, roll, c.step_seconds * s / kSamples);
      if (zone.contains({at.x, at.y})) return false;
    }
    return true;
  };
  Plan<double> previous;
  std::mt19937_64 unused(0);
  for (int step = 0; step < kSteps; ++step) {
    const GeolocationPlanningResult result =
        planner.plan({pose}, belief, Objective(Measure::kMinEigenvalue, MatrixKind::kInformation),
                     unused, Deadline::never(), &previous);
    previous = result.plan;
    const double roll = planner.firstControls(result, {pose}).front();
    ASSERT_TRUE(model.admissible(pose, roll)) << "step " << step;
    const bool was_inside = distance(pose) < zone.radius;
    // Entering is forced only when no admissible roll keeps clear.
    bool forced = !was_inside;
    for (int k = 0; k <= 48 && forced; ++k) {
      const double other = std::clamp(
          pose.roll - parameters.roll_rate_limit + 2.0 * parameters.roll_rate_limit * k / 48,
          -parameters.bank_limit, parameters.bank_limit);
      forced = !clearOf(pose, other);
    }
    for (int s = 1; s <= kSamples; ++s) {
      const UavPose at = model.propagate(pose, roll, c.step_seconds * s / kSamples);
      ASSERT_TRUE(config.area.contains({at.x, at.y})) << "step " << step << " leaves the area";
    }
    const UavPose next = model.propagate(pose, roll, c.step_seconds);
    if (was_inside) {
      EXPECT_GE(distance(next), distance(pose)) << "step " << step << " goes deeper";
    } else if (!forced) {
      EXPECT_TRUE(clearOf(pose, roll)) << "step " << step << " enters the zone";
    }
    pose = next;
  }
  EXPECT_GE(distance(pose), zone.radius) << "still inside after " << kSteps << " steps";
}

INSTANTIATE_TEST_SUITE_P(StressRuns, JumpedZone, ::testing::ValuesIn(jumpedZoneCases()),
                         [](const ::testing::TestParamInfo<JumpedZoneCase>& info) {
                           return std::string(info.param.run);
                         });

Plan<double> planOf(const GeolocationPlanner& planner, const UavPose& pose,
                    const GeolocationBelief& belief, const Plan<double>* previous) {
  std::mt19937_64 unused(0);
  return planner
      .plan({pose}, belief, Objective(Measure::kMinEigenvalue, MatrixKind::kInformation), unused,
            Deadline::never(), previous)
      .plan;
}

TEST(CommittedPlan, AmongEquallyGoodPlansTheLastPlanShiftedIsFlown) {
  GeolocationPlannerConfig config = oneUavConfig();
  config.settings.horizon = 4;
  config.settings.max_doublings = 0;
  const GeolocationPlanner planner(config);
  // A target 5 km away: no plan sees it, so every feasible plan scores the same.
  const UavPose pose{0.0, 0.0, 400.0, 0.0, 0.0};
  const GeolocationBelief belief = targetAt({5000.0, 0.0});
  const Plan<double> fresh = planOf(planner, pose, belief, nullptr);
  ASSERT_EQ(fresh.horizonSteps(), 4);
  const double level = config.uavs[0].roll_options[0];
  const double left = config.uavs[0].roll_options[2];
  for (const auto& step : fresh.controls) EXPECT_EQ(step[0], level) << "first option on ties";

  Plan<double> previous;
  previous.controls = {{level}, {left}, {left}, {left}};
  previous.options = {{0}, {2}, {2}, {2}};
  const Plan<double> kept = planOf(planner, pose, belief, &previous);
  EXPECT_EQ(kept.score, fresh.score);
  ASSERT_EQ(kept.horizonSteps(), 4);
  for (const auto& step : kept.controls) EXPECT_EQ(step[0], left);
  EXPECT_EQ(kept.options, (std::vector<std::vector<int>>{{2}, {2}, {2}, {2}}));
}

TEST(CommittedPlan, NeverLowersThePlannedObjective) {
  // Random previous plans near a target: the plan flown scores the optimum, kept or not.
  GeolocationPlannerConfig config = oneUavConfig();
  config.settings.horizon = 3;
  const GeolocationPlanner planner(config);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> offset(-400.0, 400.0);
  std::uniform_int_distribution<int> option(0, 2);
  int kept = 0;
  for (int instance = 0; instance < 150; ++instance) {
    const UavPose pose{0.0, 0.0, 400.0, 0.0, 0.0};
    const GeolocationBelief belief = targetAt({offset(random), offset(random)});
    const Plan<double> fresh = planOf(planner, pose, belief, nullptr);
    if (fresh.hold_steps != 1) continue;
    Plan<double> previous;
    for (int step = 0; step < fresh.horizonSteps(); ++step) {
      const int chosen = option(random);
      previous.controls.push_back({config.uavs[0].roll_options[chosen]});
      previous.options.push_back({chosen});
    }
    const Plan<double> flown = planOf(planner, pose, belief, &previous);
    EXPECT_EQ(flown.score, fresh.score) << "instance " << instance;
    kept += flown.controls != fresh.controls ? 1 : 0;
  }
  EXPECT_GT(kept, 0) << "some random plans tie with the optimum and are kept";
}

TEST(CommittedPlan, WithALongTermRewardTheKeptPlanMustNotLoseOnIt) {
  // A target 5 km north of a UAV heading east: no plan sees it, every plan ties on the
  // objective, and the reward ranks the ties: the plan turns left, towards it. A previous plan
  // that turns right would tie on the objective but lose on the reward: it is not kept; one that
  // turns left as the optimum does is.
  GeolocationPlannerConfig config = oneUavConfig();
  config.settings.horizon = 4;
  config.settings.max_doublings = 0;
  config.settings.long_term_reward.enabled = true;
  const GeolocationPlanner planner(config);
  const UavPose pose{0.0, 0.0, 400.0, 0.0, 0.0};
  const GeolocationBelief belief = targetAt({0.0, 5000.0});
  const Plan<double> fresh = planOf(planner, pose, belief, nullptr);
  ASSERT_EQ(fresh.horizonSteps(), 4);
  const double level = config.uavs[0].roll_options[0];
  const double right = config.uavs[0].roll_options[1];
  const double left = config.uavs[0].roll_options[2];
  EXPECT_EQ(fresh.controls.front()[0], left);
  EXPECT_GT(fresh.long_term_reward, 0.0);

  Plan<double> away;
  away.controls = {{level}, {right}, {right}, {right}};
  away.options = {{0}, {1}, {1}, {1}};
  const Plan<double> not_kept = planOf(planner, pose, belief, &away);
  EXPECT_EQ(not_kept.controls, fresh.controls);
  EXPECT_EQ(not_kept.long_term_reward, fresh.long_term_reward);

  Plan<double> towards;
  towards.controls = {{level}, fresh.controls[0], fresh.controls[1], fresh.controls[2]};
  towards.options = {{0}, fresh.options[0], fresh.options[1], fresh.options[2]};
  const Plan<double> kept = planOf(planner, pose, belief, &towards);
  EXPECT_EQ(kept.score, fresh.score);
  EXPECT_GE(kept.long_term_reward, fresh.long_term_reward);
}

TEST(LongTermRewardPlanner, OnlyTheExactMpcRanksByIt) {
  // With the option on, the exact mpc's plan carries its reward; greedy (the paper's baseline)
  // and the option off plan without one.
  GeolocationPlannerConfig config = oneUavConfig();
  config.settings.horizon = 3;
  config.settings.max_doublings = 0;
  const UavPose pose{0.0, 0.0, 400.0, 0.0, 0.0};
  const GeolocationBelief belief = targetAt({0.0, 5000.0});
  EXPECT_EQ(planOf(GeolocationPlanner(config), pose, belief, nullptr).long_term_reward,
            -std::numeric_limits<double>::infinity());
  config.settings.long_term_reward.enabled = true;
  config.settings.long_term_reward.discount = 0.8;
  EXPECT_GT(planOf(GeolocationPlanner(config), pose, belief, nullptr).long_term_reward, 0.0);
  config.settings.strategy = Strategy::kGreedy;
  EXPECT_EQ(planOf(GeolocationPlanner(config), pose, belief, nullptr).long_term_reward,
            -std::numeric_limits<double>::infinity());
  config.settings.long_term_reward.discount = 1.0;
  EXPECT_THROW(GeolocationPlanner{config}, InvalidArgument);
}

}  // namespace
}  // namespace igmpc
