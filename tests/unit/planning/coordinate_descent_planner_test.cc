// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "igmpc/planning/coordinate_descent_planner.h"
#include "igmpc/planning/exhaustive_tree_search.h"
#include "igmpc/planning/geolocation_planner.h"
#include "igmpc/planning/geolocation_prediction.h"
#include "planning_test_instances.h"
#include "search_instances.h"

namespace igmpc {
namespace {

using testing::measureNumber;

CoordinateDescentOptions descentOptions(int decisions, int max_doublings) {
  CoordinateDescentOptions options;
  options.decisions = decisions;
  options.max_doublings = max_doublings;
  return options;
}

/// The exact joint EETS (branch and bound) at the hold of `doubling` only.
Plan<double> exactAtDoubling(const GeolocationPrediction& problem, int decisions, int doubling) {
  TreeSearchOptions options;
  options.decisions = decisions;
  options.max_doublings = doubling;
  options.first_doubling = doubling;
  return ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(problem, Deadline::never());
}

/// The plan is the full horizon, within every hard constraint of the joint problem, ends viable,
/// and its score is the joint objective of rolling it out.
void expectFeasibleTeamPlan(const GeolocationPrediction& problem,
                            const CoordinateDescentResult& result, int decisions) {
  ASSERT_FALSE(result.plan.empty());
  EXPECT_EQ(result.plan.horizonSteps(), decisions * result.plan.hold_steps);
  ASSERT_EQ(static_cast<int>(result.plan.options.size()), decisions);
  for (int t = 0; t < result.plan.horizonSteps(); ++t) {
    for (int i = 0; i < problem.robotCount(); ++i) {
      EXPECT_EQ(result.plan.controls[t][i],
                problem.options(i)[result.plan.options[t / result.plan.hold_steps][i]]);
    }
  }
  const auto leaf = problem.rollout(result.plan.controls);
  ASSERT_TRUE(leaf.has_value()) << "the plan breaks a hard constraint";
  EXPECT_TRUE(problem.viable(*leaf)) << "the plan ends where a UAV cannot keep clear";
  EXPECT_EQ(result.plan.score, problem.score(*leaf));
  EXPECT_EQ(result.objective, problem.value(*leaf));
}

TEST(CoordinateDescentPlanner, EqualsTheExactOptimumForOneRobot) {
  std::mt19937_64 random(61);
  int compared = 0;
  for (int instance = 0; instance < 80; ++instance) {
    SCOPED_TRACE(instance);
    const int decisions = 2 + instance % 4;
    const GeolocationPrediction problem =
        instance % 2 == 0 ? testing::randomGeolocationInstance(random, 1, 1 + instance % 4,
                                                               measureNumber(instance / 2))
                          : testing::spreadGeolocationInstance(random, 1, 2 + instance % 3,
                                                               measureNumber(instance / 2));
    TreeSearchOptions options;
    options.decisions = decisions;
    options.max_doublings = 2;
    const Plan<double> exact =
        ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(problem, Deadline::never());
    const CoordinateDescentResult result =
        CoordinateDescentPlanner(descentOptions(decisions, 2)).solve(problem, Deadline::never());
    CoordinateDescentOptions without_tie_break = descentOptions(decisions, 2);
    without_tie_break.tie_break = false;
    const CoordinateDescentResult plain =
        CoordinateDescentPlanner(without_tie_break).solve(problem, Deadline::never());
    if (exact.status != PlannerStatus::kExactSolution) continue;  // no full plan to compare
    ++compared;
    for (const CoordinateDescentResult* planned : {&result, &plain}) {
      EXPECT_EQ(planned->status, CoordinateDescentStatus::kConverged);
      EXPECT_EQ(planned->plan.status, PlannerStatus::kApproximateSolution);
      EXPECT_EQ(planned->plan.score, exact.score);
      EXPECT_EQ(planned->plan.doublings, exact.doublings);
      expectFeasibleTeamPlan(problem, *planned, decisions);
    }
    // Without the tie-break the very plan; with it, possibly another of the same objective that
    // gathers more information (log det).
    EXPECT_EQ(plain.plan.controls, exact.controls);
  }
  EXPECT_GE(compared, 60);
}

/// A copy of `problem` in which every target has the same prior (as in the shipped missions):
/// min eig is then flat for any robot that cannot see every target (a plateau).
GeolocationPrediction withEqualPriors(const GeolocationPrediction& problem) {
  std::vector<TargetBelief> targets(problem.targetCount());
  for (int j = 0; j < problem.targetCount(); ++j) {
    targets[j].id = TargetId(j);
    targets[j].estimate = problem.estimates()[j];
    targets[j].information = problem.root().information.front();
  }
  return GeolocationPrediction(problem.uavs(), problem.root().poses,
                               GeolocationBelief(std::move(targets)), problem.safeRegion(),
                               problem.objective(), problem.stepSeconds(), problem.arcSamples());
}

bool nearlyEqual(double a, double b) { return std::abs(a - b) <= 1e-12 * std::abs(b); }

TEST(CoordinateDescentPlanner, NeverBeatsTheExactOptimumForSmallTeams) {
  std::mt19937_64 random(62);
  int compared = 0, optimal_singles = 0, optimal = 0, pairs_helped = 0, improved_by_rounds = 0;
  for (int instance = 0; instance < 90; ++instance) {
    SCOPED_TRACE(instance);
    const int robots = 2 + instance % 2;
    const int decisions = robots == 2 ? 3 + instance % 2 : 3;
    const int targets = 3 + instance % 4;
    const Measure measure =
        instance % 3 == 0 ? measureNumber(instance / 3) : Measure::kMinEigenvalue;
    const GeolocationPrediction drawn =
        instance % 2 == 0 ? testing::randomGeolocationInstance(random, robots, targets, measure)
                          : testing::spreadGeolocationInstance(random, robots, targets, measure);
    const GeolocationPrediction problem = instance % 3 != 0 ? withEqualPriors(drawn) : drawn;
    CoordinateDescentOptions singles_only = descentOptions(decisions, 1);
    singles_only.max_block_robots = 1;
    const CoordinateDescentResult singles =
        CoordinateDescentPlanner(singles_only).solve(problem, Deadline::never());
    const CoordinateDescentResult result =
        CoordinateDescentPlanner(descentOptions(decisions, 1)).solve(problem, Deadline::never());
    if (result.status == CoordinateDescentStatus::kInfeasible) {
      EXPECT_TRUE(result.plan.empty());
      EXPECT_EQ(singles.status, CoordinateDescentStatus::kInfeasible);
      // At every hold tried some robot has no viable sequence, so neither has the team.
      TreeSearchOptions options;
      options.decisions = decisions;
      options.max_doublings = 1;
      EXPECT_NE(ExhaustiveTreeSearch<GeolocationPrediction>(options)
                    .solve(problem, Deadline::never())
                    .status,
                PlannerStatus::kExactSolution);
      continue;
    }
    ++compared;
    for (const CoordinateDescentResult* planned : {&singles, &result}) {
      ASSERT_EQ(planned->status, CoordinateDescentStatus::kConverged);
      expectFeasibleTeamPlan(problem, *planned, decisions);
      const Plan<double> exact = exactAtDoubling(problem, decisions, planned->plan.doublings);
      ASSERT_EQ(exact.status, PlannerStatus::kExactSolution);
      EXPECT_LE(planned->plan.score, exact.score + 1e-12 * std::abs(exact.score));
      const bool at_optimum = nearlyEqual(planned->plan.score, exact.score);
      (planned == &singles ? optimal_singles : optimal) += at_optimum ? 1 : 0;
      ASSERT_EQ(static_cast<int>(planned->objective_by_round.size()), planned->rounds + 1);
      for (std::size_t r = 1; r < planned->objective_by_round.size(); ++r) {
        EXPECT_GE(planned->objective_by_round[r], planned->objective_by_round[r - 1]);
      }
    }
    // Pairs of a team of two are the whole joint tree: the exact optimum, with the same
    // doubling as the EETS.
    if (robots == 2) {
      TreeSearchOptions options;
      options.decisions = decisions;
      options.max_doublings = 1;
      const Plan<double> exact =
          ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(problem, Deadline::never());
      EXPECT_EQ(result.plan.doublings, exact.doublings);
      EXPECT_TRUE(nearlyEqual(result.plan.score, exact.score))
          << result.plan.score << " vs " << exact.score;
    }
    // The pair rounds start where the single-robot rounds converged and only improve on it.
    if (result.plan.doublings == singles.plan.doublings) {
      EXPECT_GE(result.plan.score, singles.plan.score - 1e-12 * std::abs(singles.plan.score));
      if (result.plan.score > singles.plan.score) ++pairs_helped;
    }
    if (singles.objective_by_round.back() > singles.objective_by_round.front()) {
      ++improved_by_rounds;
    }
  }
  EXPECT_GE(compared, 55);
  RecordProperty("compared", compared);
  RecordProperty("optimal_single_robot_rounds", optimal_singles);
  RecordProperty("optimal_with_pairs", optimal);
  RecordProperty("pairs_helped", pairs_helped);
  RecordProperty("improved_by_rounds", improved_by_rounds);
  EXPECT_GT(improved_by_rounds, 0);  // the rounds after the seed do improve some plans
}

TEST(CoordinateDescentPlanner, PairsReachTheOptimumWhereSingleRobotsStall) {
  // Two UAVs, five targets of equal prior: min eig rises only if the two together see all five,
  // which a robot searching alone may never find from where the other one is.
  std::mt19937_64 random(62);
  int compared = 0, stalled = 0;
  for (int instance = 0; instance < 300; ++instance) {
    SCOPED_TRACE(instance);
    const GeolocationPrediction problem =
        withEqualPriors(testing::randomGeolocationInstance(random, 2, 5));
    const int decisions = 4;
    const CoordinateDescentResult result =
        CoordinateDescentPlanner(descentOptions(decisions, 0)).solve(problem, Deadline::never());
    if (result.plan.empty()) continue;
    ++compared;
    CoordinateDescentOptions singles_only = descentOptions(decisions, 0);
    singles_only.max_block_robots = 1;
    const CoordinateDescentResult singles =
        CoordinateDescentPlanner(singles_only).solve(problem, Deadline::never());
    const Plan<double> exact = exactAtDoubling(problem, decisions, 0);
    EXPECT_TRUE(nearlyEqual(result.plan.score, exact.score))
        << result.plan.score << " vs " << exact.score;
    EXPECT_LE(singles.plan.score, exact.score + 1e-12 * std::abs(exact.score));
    if (!nearlyEqual(singles.plan.score, exact.score)) ++stalled;
  }
  EXPECT_GE(compared, 150);
  RecordProperty("compared", compared);
  RecordProperty("stalled_single_robot_rounds", stalled);
  EXPECT_GT(stalled, 0);  // else this test shows nothing about the pairs
}

TEST(CoordinateDescentPlanner, IsDeterministic) {
  // Two copies of the first instance of the stream with a team plan.
  std::mt19937_64 random(63);
  const CoordinateDescentPlanner planner(descentOptions(3, 1));
  std::uint64_t seed = 0;
  for (int instance = 0; instance < 20 && seed == 0; ++instance) {
    const std::uint64_t candidate = random();
    std::mt19937_64 stream(candidate);
    const GeolocationPrediction problem = testing::randomGeolocationInstance(stream, 3, 4);
    if (!planner.solve(problem, Deadline::never()).plan.empty()) seed = candidate;
  }
  ASSERT_NE(seed, 0u);
  std::mt19937_64 first_random(seed), second_random(seed);
  const GeolocationPrediction first = testing::randomGeolocationInstance(first_random, 3, 4);
  const GeolocationPrediction second = testing::randomGeolocationInstance(second_random, 3, 4);
  const CoordinateDescentResult a = planner.solve(first, Deadline::never());
  const CoordinateDescentResult b = planner.solve(second, Deadline::never());
  ASSERT_FALSE(a.plan.empty());
  EXPECT_EQ(a.plan.controls, b.plan.controls);
  EXPECT_EQ(a.plan.score, b.plan.score);
  EXPECT_EQ(a.rounds, b.rounds);
  EXPECT_EQ(a.objective_by_round, b.objective_by_round);
  EXPECT_EQ(a.plan.nodes_expanded, b.plan.nodes_expanded);
  const CoordinateDescentResult again = planner.solve(first, Deadline::never(), &a.plan);
  const CoordinateDescentResult same = planner.solve(second, Deadline::never(), &b.plan);
  EXPECT_EQ(again.plan.controls, same.plan.controls);
  EXPECT_EQ(again.objective_by_round, same.objective_by_round);
}

TEST(CoordinateDescentPlanner, APassedDeadlineStillGivesAFeasiblePlan) {
  std::mt19937_64 random(64);
  int checked = 0;
  for (int instance = 0; instance < 20; ++instance) {
    SCOPED_TRACE(instance);
    const GeolocationPrediction problem = testing::randomGeolocationInstance(random, 3, 5);
    Deadline passed;
    passed.at = Clock::now();
    const CoordinateDescentResult result =
        CoordinateDescentPlanner(descentOptions(4, 0)).solve(problem, passed);
    if (result.status == CoordinateDescentStatus::kInfeasible) {
      // Not the deadline's doing: the team has no plan of the full horizon at all.
      EXPECT_NE(exactAtDoubling(problem, 4, 0).status, PlannerStatus::kExactSolution);
      continue;
    }
    ++checked;
    EXPECT_EQ(result.status, CoordinateDescentStatus::kDeadline);
    EXPECT_EQ(result.plan.status, PlannerStatus::kTimeout);
    EXPECT_EQ(result.rounds, 0);
    EXPECT_EQ(result.objective_by_round.size(), 1u);  // the seed only
    expectFeasibleTeamPlan(problem, result, 4);
  }
  EXPECT_GE(checked, 5);
}

TEST(CoordinateDescentPlanner, SeedsFromThePreviousPlanShiftedByOneStep) {
  std::mt19937_64 random(65);
  int seeded = 0;
  for (int instance = 0; instance < 20; ++instance) {
    SCOPED_TRACE(instance);
    const GeolocationPrediction problem = testing::randomGeolocationInstance(random, 3, 4);
    const int decisions = 3;
    const CoordinateDescentPlanner planner(descentOptions(decisions, 0));
    const CoordinateDescentResult first = planner.solve(problem, Deadline::never());
    if (first.plan.empty()) continue;
    // The next step's problem: the first joint control executed, the belief unchanged.
    const auto moved = problem.rollout({first.plan.controls.front()});
    ASSERT_TRUE(moved.has_value());
    std::vector<TargetBelief> targets(problem.targetCount());
    for (int j = 0; j < problem.targetCount(); ++j) {
      targets[j].id = TargetId(j);
      targets[j].estimate = problem.estimates()[j];
      targets[j].information = problem.root().information[j];
    }
    const GeolocationPrediction next(
        problem.uavs(), moved->poses, GeolocationBelief(std::move(targets)), problem.safeRegion(),
        problem.objective(), problem.stepSeconds(), problem.arcSamples());
    const CoordinateDescentResult second = planner.solve(next, Deadline::never(), &first.plan);
    if (second.plan.empty()) continue;
    expectFeasibleTeamPlan(next, second, decisions);
    if (second.seeded_robots != next.robotCount()) continue;  // a shifted part was not viable
    ++seeded;
    // The seed is the old plan's steps 1.. with its last decision repeated.
    std::vector<std::vector<double>> shifted(first.plan.controls.begin() + 1,
                                             first.plan.controls.end());
    shifted.push_back(first.plan.controls.back());
    const auto seed_leaf = next.rollout(shifted);
    ASSERT_TRUE(seed_leaf.has_value());
    EXPECT_EQ(second.objective_by_round.front(), next.value(*seed_leaf));
    EXPECT_GE(second.objective, second.objective_by_round.front());
  }
  EXPECT_GE(seeded, 10);
}

TEST(CoordinateDescentPlanner, RejectsInvalidOptions) {
  CoordinateDescentOptions options;
  options.decisions = 0;
  EXPECT_THROW(CoordinateDescentPlanner{options}, InvalidArgument);
  options = CoordinateDescentOptions();
  options.max_rounds = -1;
  EXPECT_NE(options.validate().find("max_rounds"), std::string::npos);
}

/// The planner config and belief of a random instance, for GeolocationPlanner.
struct PlannerInstance {
  GeolocationPlannerConfig config;
  GeolocationBelief belief;
  std::vector<UavPose> poses;
};

PlannerInstance plannerInstance(const GeolocationPrediction& problem) {
  PlannerInstance instance;
  instance.config.uavs = problem.uavs();
  instance.config.fixed_rolls.assign(problem.robotCount(), 0.0);
  instance.config.area = problem.safeRegion().area();
  instance.config.safety_distance = 5.0;
  instance.config.step_seconds = problem.stepSeconds();
  instance.config.arc_samples = problem.arcSamples();
  std::vector<TargetBelief> targets(problem.targetCount());
  for (int j = 0; j < problem.targetCount(); ++j) {
    targets[j].id = TargetId(j);
    targets[j].estimate = problem.estimates()[j];
    targets[j].information = problem.root().information[j];
  }
  instance.belief = GeolocationBelief(std::move(targets));
  instance.poses = problem.root().poses;
  return instance;
}

TEST(CoordinateDescentPlanner, IsTheGeolocationPlannersTeamSearchWhenConfigured) {
  std::mt19937_64 random(66);
  const GeolocationPrediction problem = testing::randomGeolocationInstance(random, 2, 3);
  PlannerInstance instance = plannerInstance(problem);
  instance.config.settings.horizon = 3;
  instance.config.settings.max_doublings = 1;
  instance.config.settings.team_search = TeamSearch::kCoordinateDescent;
  const GeolocationPlanner planner(instance.config);
  const Objective objective(Measure::kMinEigenvalue, MatrixKind::kInformation);
  std::mt19937_64 unused(0);
  const GeolocationPlanningResult result =
      planner.plan(instance.poses, instance.belief, objective, unused, Deadline::never());
  ASSERT_TRUE(result.team_search_status.has_value());
  EXPECT_EQ(*result.team_search_status, CoordinateDescentStatus::kConverged);
  // The same as the planner on the problem GeolocationPlanner builds.
  const GeolocationPrediction built(instance.config.uavs, instance.poses, instance.belief,
                                    planner.planningRegion(instance.poses, instance.belief),
                                    objective, instance.config.step_seconds,
                                    instance.config.arc_samples);
  const CoordinateDescentResult direct =
      CoordinateDescentPlanner(descentOptions(3, 1)).solve(built, Deadline::never());
  EXPECT_EQ(result.plan.controls, direct.plan.controls);
  EXPECT_EQ(result.team_search_rounds, direct.rounds);

  instance.config.settings.team_search = TeamSearch::kExact;
  const GeolocationPlanningResult exact =
      GeolocationPlanner(instance.config)
          .plan(instance.poses, instance.belief, objective, unused, Deadline::never());
  EXPECT_FALSE(exact.team_search_status.has_value());
  EXPECT_LE(result.plan.score, exact.plan.score + 1e-12 * std::abs(exact.plan.score));
}

TEST(PlannerSettings, ThreadsAndTeamSearchAreValidated) {
  PlannerSettings settings;
  EXPECT_EQ(settings.validate(), "");
  settings.threads = 0;
  EXPECT_NE(settings.validate().find("threads"), std::string::npos);
  EXPECT_EQ(parseTeamSearch("coordinate_descent"), TeamSearch::kCoordinateDescent);
  EXPECT_EQ(parseTeamSearch(teamSearchName(TeamSearch::kExact)), TeamSearch::kExact);
  EXPECT_THROW(parseTeamSearch("joint"), InvalidArgument);
}

}  // namespace
}  // namespace igmpc
