// GeolocationPlanner: the fallback flown when no plan exists (for example after an estimate
// update has moved a no-go zone next to a UAV), and the tie-break that keeps the last plan.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace igmpc
