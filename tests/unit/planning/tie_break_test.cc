// SPDX-License-Identifier: Apache-2.0
// The exact search's tie-break on plateaus (issue 18, item 4; docs/models.md "Breaking ties on
// plateaus"): plans ranked lexicographically by (objective, sum of the logs of the plateau
// targets' extreme eigenvalues), exact for the objective, with branch and bound pruning on both.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>
#include <vector>

#include "igmpc/core/angles.h"
#include "igmpc/planning/exhaustive_tree_search.h"
#include "igmpc/planning/geolocation_prediction.h"
#include "igmpc/planning/splam_prediction.h"
#include "planning_test_instances.h"
#include "search_instances.h"

namespace igmpc {
namespace {

using testing::expectSamePlan;
using testing::searchOptions;

static_assert(HasTieBreak<GeolocationPrediction> && HasTieBreakBound<GeolocationPrediction>);
static_assert(!HasTieBreak<SplamPrediction>, "SPLAM is searched without a tie-break");

/// `problem` with every target's prior replaced by one and the same (equal priors, as at the
/// start of every shipped mission) and the plateau tie-break set.
GeolocationPrediction withEqualPriors(const GeolocationPrediction& problem, double horizontal) {
  GeolocationBelief belief;
  const Eigen::Matrix3d covariance =
      Eigen::Vector3d(horizontal * horizontal, horizontal * horizontal, 25.0).asDiagonal();
  for (int j = 0; j < problem.targetCount(); ++j) {
    TargetBelief target;
    target.id = TargetId(j);
    target.estimate = problem.estimates()[j];
    target.information = covariance.inverse();
    belief.insert(target);
  }
  GeolocationPrediction equal(problem.uavs(), problem.root().poses, belief, problem.safeRegion(),
                              problem.objective(), problem.stepSeconds(), problem.arcSamples());
  equal.setPlateauTieBreak(true);
  return equal;
}

/// Small random instances with the tie-break: equal priors (every plan that misses a target ties
/// on min eig) or the spread instances' unequal ones (ties where targets are out of reach).
GeolocationPrediction tieBreakInstance(std::mt19937_64& random, int instance) {
  const int uavs = 1 + instance % 2;
  const int targets = 2 + instance % 3;
  const Measure measure = instance % 4 == 3 ? Measure::kMaxEigenvalue : Measure::kMinEigenvalue;
  GeolocationPrediction spread = testing::spreadGeolocationInstance(random, uavs, targets, measure);
  if (instance % 3 != 2) return withEqualPriors(spread, 12.0);
  spread.setPlateauTieBreak(true);
  return spread;
}

/// The same problem without the tie-break: the search of before.
GeolocationPrediction withoutTieBreak(GeolocationPrediction problem) {
  problem.setPlateauTieBreak(false);
  return problem;
}

TEST(TieBreak, PlanIsLexicographicallyOptimalAndPruningNeverLosesIt) {
  std::mt19937_64 random(1818);
  int decided_by_tie_break = 0;  ///< The plan differs from the search without a tie-break.
  int pruned = 0;                ///< Branch and bound expanded fewer nodes than the plain tree.
  int instances = 0;
  for (int instance = 0; instance < 48; ++instance) {
    SCOPED_TRACE(instance);
    const GeolocationPrediction problem = tieBreakInstance(random, instance);
    const int decisions = problem.robotCount() == 2 ? 2 : 2 + instance % 3;
    const int max_doublings = 1 + instance % 2;
    const auto brute = testing::bruteForceWithDoubling(problem, decisions, max_doublings);
    const auto plain = ExhaustiveTreeSearch<GeolocationPrediction>(
                           searchOptions(decisions, max_doublings, false, false, 1))
                           .solve(problem, Deadline::never());
    const auto bounded = ExhaustiveTreeSearch<GeolocationPrediction>(
                             searchOptions(decisions, max_doublings, true, true, 1))
                             .solve(problem, Deadline::never());
    testing::expectSameAsBruteForce(brute, plain);
    testing::expectSameAsBruteForce(brute, bounded);
    expectSamePlan(plain, bounded);
    ++instances;
    if (bounded.nodes_expanded < plain.nodes_expanded) ++pruned;
    if (bounded.status != PlannerStatus::kExactSolution) continue;
    // Exact for the objective: at the plan's hold, no plan of the search without a tie-break
    // scores higher.
    TreeSearchOptions same_hold = searchOptions(decisions, bounded.doublings, true, true, 1);
    same_hold.first_doubling = bounded.doublings;
    const auto primary = ExhaustiveTreeSearch<GeolocationPrediction>(same_hold).solve(
        withoutTieBreak(problem), Deadline::never());
    EXPECT_EQ(primary.score, bounded.score);
    if (problem.hasTieBreak()) {
      EXPECT_GE(bounded.tie_break_score, problem.tieBreakScore(*problem.rollout(primary.controls)));
    }
    if (primary.controls != bounded.controls) ++decided_by_tie_break;
  }
  EXPECT_EQ(instances, 48);
  // The comparison means something: the tie-break chose the plan (7 of 48 measured), and pruning
  // happened (31 of 48).
  EXPECT_GE(decided_by_tie_break, 5);
  EXPECT_GE(pruned, 20);
}

/// Two UAVs each near one of three targets with equal priors, the third out of reach at any
/// doubling: no plan raises min eig.
GeolocationPrediction plateauInstance() {
  std::vector<PlanningUav> uavs;
  std::vector<UavPose> poses;
  for (int i = 0; i < 2; ++i) {
    uavs.push_back(testing::searchUav(25.0));
    UavPose pose;
    pose.x = -60.0;
    pose.y = 400.0 * i;
    pose.altitude = 100.0 + 30.0 * i;
    pose.heading = 0.0;
    poses.push_back(pose);
  }
  GeolocationBelief belief;
  const Eigen::Vector3d estimates[] = {{0.0, 0.0, 0.0}, {0.0, 400.0, 0.0}, {2500.0, -2500.0, 0.0}};
  for (int j = 0; j < 3; ++j) {
    TargetBelief target;
    target.id = TargetId(j);
    target.estimate = estimates[j];
    target.information = Eigen::Vector3d(1.0 / 400.0, 1.0 / 400.0, 1.0 / 25.0).asDiagonal();
    belief.insert(target);
  }
  WorkingArea area;
  area.min_corner = Eigen::Vector2d(-3000.0, -3000.0);
  area.max_corner = Eigen::Vector2d(3000.0, 3000.0);
  return GeolocationPrediction(std::move(uavs), std::move(poses), belief, SafeRegion(area, {}),
                               Objective(Measure::kMinEigenvalue, MatrixKind::kInformation), 1.0,
                               3);
}

TEST(TieBreak, OnAPlateauThePlanObservesInsteadOfDoublingToTheMaximum) {
  GeolocationPrediction problem = plateauInstance();
  const TreeSearchOptions options = searchOptions(3, 3, true, true, 1);
  const auto before =
      ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(problem, Deadline::never());
  // The search without a tie-break: nothing raises min eig, so it doubles to the maximum.
  EXPECT_EQ(before.doublings, 3);
  EXPECT_FALSE(before.gains_information);
  EXPECT_EQ(before.score, problem.score(problem.root()));

  problem.setPlateauTieBreak(true);
  const auto after =
      ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(problem, Deadline::never());
  EXPECT_EQ(after.status, PlannerStatus::kExactSolution);
  EXPECT_LT(after.doublings, before.doublings);
  EXPECT_EQ(after.doublings, 0);
  EXPECT_TRUE(after.gains_information);
  EXPECT_EQ(after.score, before.score);  // min eig cannot rise: the tie-break chose the plan
  const double root_tie = problem.tieBreakScore(problem.root());
  EXPECT_GT(after.tie_break_score, root_tie);
  // Both UAVs' targets are seen: the plan beats each UAV observing alone.
  const auto node = problem.rollout(after.controls);
  ASSERT_TRUE(node.has_value());
  EXPECT_EQ(problem.tieBreakScore(*node), after.tie_break_score);
  EXPECT_NE(node->information[0], problem.root().information[0]);
  EXPECT_NE(node->information[1], problem.root().information[1]);
  EXPECT_EQ(node->information[2], problem.root().information[2]);
  testing::expectSameAsBruteForce(testing::bruteForceWithDoubling(problem, 3, 3), after);
}

TEST(TieBreak, OnlyThePlateausTargetsCount) {
  // The far target's prior is the weakest: it alone holds the minimum, which is no plateau, and
  // no plan reaches it, so observing the near targets gains nothing: the search doubles as
  // without a tie-break and returns the same plan.
  const GeolocationPrediction equal = plateauInstance();
  GeolocationBelief belief = equal.rootBelief();
  std::vector<TargetBelief> targets = belief.targets();
  GeolocationBelief weaker;
  for (TargetBelief target : targets) {
    if (target.id == TargetId(2)) target.information *= 0.5;
    weaker.insert(target);
  }
  GeolocationPrediction problem(equal.uavs(), equal.root().poses, weaker, equal.safeRegion(),
                                equal.objective(), equal.stepSeconds(), equal.arcSamples());
  const TreeSearchOptions options = searchOptions(3, 3, true, true, 1);
  const auto without =
      ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(problem, Deadline::never());
  problem.setPlateauTieBreak(true);
  EXPECT_FALSE(problem.hasTieBreak());
  EXPECT_TRUE(problem.tieBreakTargets().empty());
  const auto with =
      ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(problem, Deadline::never());
  EXPECT_EQ(with.doublings, 3);
  EXPECT_FALSE(with.gains_information);
  EXPECT_EQ(with.controls, without.controls);
  EXPECT_EQ(with.score, without.score);
  // With equal priors all three are on it; with the near target 1 weaker too, 1 and 2.
  GeolocationPrediction all = plateauInstance();
  all.setPlateauTieBreak(true);
  EXPECT_TRUE(all.hasTieBreak());
  EXPECT_EQ(all.tieBreakTargets(), (std::vector<int>{0, 1, 2}));
  GeolocationBelief two_weaker;
  for (TargetBelief target : targets) {
    if (target.id != TargetId(0)) target.information *= 0.5;
    two_weaker.insert(target);
  }
  GeolocationPrediction pair(equal.uavs(), equal.root().poses, two_weaker, equal.safeRegion(),
                             equal.objective(), equal.stepSeconds(), equal.arcSamples());
  pair.setPlateauTieBreak(true);
  EXPECT_EQ(pair.tieBreakTargets(), (std::vector<int>{1, 2}));
  // Target 1 is seen, 2 is not: min eig stays, the tie-break rises, no doubling.
  const auto lifted =
      ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(pair, Deadline::never());
  EXPECT_EQ(lifted.doublings, 0);
  EXPECT_GT(lifted.tie_break_score, pair.tieBreakScore(pair.root()));
  EXPECT_EQ(lifted.score, pair.score(pair.root()));
}

TEST(TieBreak, AnyThreadCountReturnsTheSamePlan) {
  std::mt19937_64 random(77);
  for (int instance = 0; instance < 24; ++instance) {
    SCOPED_TRACE(instance);
    const GeolocationPrediction problem =
        instance == 0 ? [] {
          GeolocationPrediction plateau = plateauInstance();
          plateau.setPlateauTieBreak(true);
          return plateau;
        }()
                      : tieBreakInstance(random, instance);
    const int decisions = problem.robotCount() == 2 ? 3 : 4;
    for (bool branch_and_bound : {false, true}) {
      const auto one = ExhaustiveTreeSearch<GeolocationPrediction>(
                           searchOptions(decisions, 1, branch_and_bound, true, 1))
                           .solve(problem, Deadline::never());
      for (int threads : {2, 3, 8}) {
        const auto many = ExhaustiveTreeSearch<GeolocationPrediction>(
                              searchOptions(decisions, 1, branch_and_bound, true, threads))
                              .solve(problem, Deadline::never());
        expectSamePlan(one, many);
      }
    }
  }
}

TEST(TieBreak, WithoutOneTheSearchIsUnchanged) {
  std::mt19937_64 random(31);
  for (int instance = 0; instance < 12; ++instance) {
    SCOPED_TRACE(instance);
    const GeolocationPrediction with = tieBreakInstance(random, instance);
    const GeolocationPrediction without = withoutTieBreak(with);
    EXPECT_FALSE(without.hasTieBreak());
    const auto plan =
        ExhaustiveTreeSearch<GeolocationPrediction>(searchOptions(2, 2, true, true, 1))
            .solve(without, Deadline::never());
    // The reference ranks by score alone, first in enumeration order among equals.
    testing::expectSameAsBruteForce(testing::bruteForceWithDoubling(without, 2, 2), plan);
    EXPECT_EQ(plan.tie_break_score, -std::numeric_limits<double>::infinity());
  }
  std::mt19937_64 trace_random(3);
  EXPECT_THROW(testing::spreadGeolocationInstance(trace_random, 1, 2, Measure::kTrace)
                   .setPlateauTieBreak(true),
               InvalidArgument);
}

TEST(TieBreak, TheSearchStillHonoursItsDeadline) {
  // Three UAVs, five decisions: 3^15 leaves, far more than 10 ms of work without pruning.
  std::mt19937_64 random(5);
  const GeolocationPrediction problem = withEqualPriors(
      testing::spreadGeolocationInstance(random, 3, 4, Measure::kMinEigenvalue), 12.0);
  ASSERT_TRUE(problem.hasTieBreak());
  for (bool branch_and_bound : {false, true}) {
    SCOPED_TRACE(branch_and_bound);
    const Clock::time_point start = Clock::now();
    const auto plan =
        ExhaustiveTreeSearch<GeolocationPrediction>(searchOptions(5, 3, branch_and_bound, true, 1))
            .solve(problem, Deadline::in(0.01));
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (!branch_and_bound) {
      EXPECT_EQ(plan.status, PlannerStatus::kTimeout);
    }
    EXPECT_LT(seconds, 0.01 + 0.05);
  }
}

}  // namespace
}  // namespace igmpc
