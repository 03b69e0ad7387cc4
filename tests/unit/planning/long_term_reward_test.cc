// SPDX-License-Identifier: Apache-2.0
// The heuristic long-term reward (Section 5.4, issue 21 part 1; docs/models.md "A long-term
// reward"): plans equal on the objective and the plateau tie-break ranked by
// R = sum_j g_j max_i gamma^(d_ij / L_i), exactly, with branch and bound pruning on its bound.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "igmpc/core/angles.h"
#include "igmpc/planning/exhaustive_tree_search.h"
#include "igmpc/planning/geolocation_prediction.h"
#include "igmpc/planning/planner_settings.h"
#include "igmpc/planning/splam_prediction.h"
#include "planning_test_instances.h"
#include "search_instances.h"

namespace igmpc {
namespace {

using testing::expectSamePlan;
using testing::searchOptions;

static_assert(HasLongTermReward<GeolocationPrediction> &&
              HasLongTermRewardBound<GeolocationPrediction>);
static_assert(!HasLongTermReward<SplamPrediction>, "SPLAM is searched without a reward");

constexpr double kDiscount = 0.9;

/// Small random instances with the reward: the spread instances (targets often out of reach, so
/// many plans tie on the objective) and the near ones (most plans observe), with and without
/// the plateau tie-break, min eig mostly, max eig and log det sometimes.
GeolocationPrediction rewardInstance(std::mt19937_64& random, int instance) {
  const int uavs = 1 + instance % 2;
  const int targets = 1 + instance % 3;
  const Measure measure = instance % 5 == 4   ? Measure::kLogDeterminant
                          : instance % 5 == 3 ? Measure::kMaxEigenvalue
                                              : Measure::kMinEigenvalue;
  GeolocationPrediction problem =
      instance % 4 == 3 ? testing::randomGeolocationInstance(random, uavs, targets, measure)
                        : testing::spreadGeolocationInstance(random, uavs, targets, measure);
  if (instance % 2 == 0 && hasPlateaus(problem.objective())) problem.setPlateauTieBreak(true);
  problem.setLongTermReward(kDiscount);
  return problem;
}

GeolocationPrediction withoutReward(GeolocationPrediction problem) {
  problem.setLongTermReward(std::nullopt);
  return problem;
}

TEST(LongTermReward, EveryExactSearchReturnsTheBruteForcePlan) {
  // Brute force: every sequence rolled out on its own and ranked (score, tie-break, reward).
  // The plain tree node by node and through the tables, branch and bound, and both on 2 and 3
  // threads must return its plan: the same controls, score, tie-break score and reward.
  std::mt19937_64 random(2121);
  int decided_by_reward = 0;  ///< The plan differs from the search without a reward.
  int pruned = 0;             ///< Branch and bound expanded fewer nodes than the plain tree.
  int doubled = 0;
  for (int instance = 0; instance < 60; ++instance) {
    SCOPED_TRACE(instance);
    const GeolocationPrediction problem = rewardInstance(random, instance);
    const int decisions = problem.robotCount() == 2 ? 2 : 2 + instance % 3;
    const int max_doublings = instance % 3;
    const auto brute = testing::bruteForceWithDoubling(problem, decisions, max_doublings);
    ASSERT_EQ(brute.status == PlannerStatus::kExactSolution, brute.long_term_reward >= 0.0);
    auto solve = [&](bool branch_and_bound, bool tables, int threads) {
      return ExhaustiveTreeSearch<GeolocationPrediction>(
                 searchOptions(decisions, max_doublings, branch_and_bound, tables, threads))
          .solve(problem, Deadline::never());
    };
    const auto plain = solve(false, false, 1);
    const auto tabled = solve(false, true, 1);
    const auto bounded = solve(true, true, 1);
    testing::expectSameAsBruteForce(brute, plain);
    testing::expectSameAsBruteForce(brute, tabled);
    testing::expectSameAsBruteForce(brute, bounded);
    for (int threads : {2, 3}) {
      SCOPED_TRACE(threads);
      testing::expectSameAsBruteForce(brute, solve(false, true, threads));
      testing::expectSameAsBruteForce(brute, solve(true, true, threads));
    }
    if (bounded.nodes_expanded < plain.nodes_expanded) ++pruned;
    if (brute.status == PlannerStatus::kExactSolution && brute.doublings > 0) ++doubled;
    const auto without =
        testing::bruteForceWithDoubling(withoutReward(problem), decisions, max_doublings);
    if (without.controls != brute.controls) ++decided_by_reward;
  }
  // The comparison means something: the reward chose the plan, pruning happened, and the
  // horizon doubled, on many instances.
  RecordProperty("decided_by_reward", decided_by_reward);
  RecordProperty("pruned", pruned);
  RecordProperty("doubled", doubled);
  EXPECT_GE(decided_by_reward, 15);
  EXPECT_GE(pruned, 15);
  EXPECT_GE(doubled, 5);
}

TEST(LongTermReward, NeverTradesTheObjectiveOrTheTieBreak) {
  // At the plan's hold, the plan with the reward scores what the plan without it scores, on the
  // objective and on the tie-break: the reward only chooses among their ties. It also doubles
  // the horizon exactly when the search without it does.
  std::mt19937_64 random(77);
  int gaining = 0;
  for (int instance = 0; instance < 40; ++instance) {
    SCOPED_TRACE(instance);
    const GeolocationPrediction problem = rewardInstance(random, instance);
    const int decisions = problem.robotCount() == 2 ? 2 : 3;
    const TreeSearchOptions options = searchOptions(decisions, 2, true, true, 1);
    const auto with =
        ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(problem, Deadline::never());
    const auto without = ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(
        withoutReward(problem), Deadline::never());
    ASSERT_EQ(with.status, without.status);
    if (with.status != PlannerStatus::kExactSolution) continue;
    EXPECT_EQ(with.doublings, without.doublings);
    EXPECT_EQ(with.gains_information, without.gains_information);
    EXPECT_EQ(with.score, without.score);
    EXPECT_EQ(with.tie_break_score, without.tie_break_score);
    EXPECT_GE(with.long_term_reward, problem.longTermReward(*problem.rollout(without.controls)));
    EXPECT_EQ(without.long_term_reward, -std::numeric_limits<double>::infinity());
    if (with.gains_information) ++gaining;
  }
  EXPECT_GE(gaining, 10) << "too few instances where some plan gathers information";
}

TEST(LongTermReward, BoundHoldsAtEveryNodeAndIsExactAtFullDepth) {
  // Every node of small trees, through the tables: the bound is at least the reward of every
  // full-depth leaf below, -infinity where there is none, equal to the reward at full depth,
  // and never above the reach bound (a UAV flies at most a step length per step, so it ends at
  // least d - (steps left) L from a ring: the bound of docs/models.md, which the tables
  // tighten).
  std::mt19937_64 random(5);
  int checked = 0;
  for (int instance = 0; instance < 24; ++instance) {
    SCOPED_TRACE(instance);
    const GeolocationPrediction problem = rewardInstance(random, instance);
    const int decisions = problem.robotCount() == 2 ? 2 : 3;
    const int hold = 1 + instance % 2;
    const GeolocationPrediction::SearchTables tables = problem.searchTables(decisions, hold);
    ASSERT_TRUE(tables.valid());
    const int robots = problem.robotCount();
    auto reachBound = [&](const GeolocationPrediction::Node& node, int depth) {
      const double steps = static_cast<double>((decisions - depth) * hold);
      double total = 0.0;
      for (int j = 0; j < problem.targetCount(); ++j) {
        double best = 0.0;
        for (int i = 0; i < robots; ++i) {
          const double term = problem.longTermViewTerm(i, node.poses[i], j);
          if (term == 0.0) continue;  // never seen from this UAV
          // gamma^(d / L) <= 1, and flying s steps nearer multiplies it by at most gamma^-s.
          best = std::max(best, std::min(1.0, term * std::pow(kDiscount, -steps) * (1 + 1e-9)));
        }
        total += problem.longTermRewardPriorities()[j] * best;
      }
      return total;
    };
    std::function<double(const GeolocationPrediction::Node&, int, const std::vector<int>&)> best;
    best = [&](const GeolocationPrediction::Node& node, int depth,
               const std::vector<int>& sequences) -> double {
      const double bound = tables.longTermRewardUpperBound(node, depth, sequences);
      if (depth == decisions) {
        EXPECT_EQ(bound, problem.longTermReward(node));
        return problem.longTermReward(node);
      }
      double below = -std::numeric_limits<double>::infinity();
      testing::forEachChild(
          problem, tables, node, depth, sequences,
          [&](const GeolocationPrediction::Node& child, const std::vector<int>& next) {
            below = std::max(below, best(child, depth + 1, next));
          });
      EXPECT_GE(bound, below) << "depth " << depth;
      if (below == -std::numeric_limits<double>::infinity()) {
        EXPECT_EQ(bound, -std::numeric_limits<double>::infinity());
      } else {
        EXPECT_LE(bound, reachBound(node, depth)) << "depth " << depth;
      }
      ++checked;
      return below;
    };
    best(problem.root(), 0, std::vector<int>(robots, 0));
  }
  EXPECT_GE(checked, 200);
}

/// One UAV at the origin heading east, 400 m up, and targets out of reach of any plan
/// considered (no plan gathers anything, at any doubling): `targets` estimates with
/// information `information` each.
GeolocationPrediction farInstance(const std::vector<Eigen::Vector3d>& targets,
                                  const std::vector<double>& information) {
  std::vector<PlanningUav> uavs = {testing::searchUav(30.0)};
  UavPose pose;
  pose.altitude = 400.0;
  GeolocationBelief belief;
  for (std::size_t j = 0; j < targets.size(); ++j) {
    TargetBelief target;
    target.id = TargetId(static_cast<int>(j));
    target.estimate = targets[j];
    target.information = Eigen::Matrix3d::Identity() * information[j];
    belief.insert(target);
  }
  WorkingArea area;
  area.min_corner = Eigen::Vector2d(-5000.0, -5000.0);
  area.max_corner = Eigen::Vector2d(5000.0, 5000.0);
  return GeolocationPrediction(std::move(uavs), {pose}, belief, SafeRegion(area, {}),
                               Objective(Measure::kMinEigenvalue, MatrixKind::kInformation), 1.0,
                               3);
}

/// The horizontal distance from the plan's end to the reward's ring round `target`.
double distanceToRing(const GeolocationPrediction& problem, const Plan<double>& plan, int target) {
  const auto end = problem.rollout(plan.controls);
  EXPECT_TRUE(end.has_value());
  const Eigen::Vector3d& estimate = problem.estimates()[target];
  const UavPose& pose = end->poses[0];
  const double ring = (pose.altitude - estimate.z()) * std::tan(degreesToRadians(30.0));
  return std::abs(std::hypot(pose.x - estimate.x(), pose.y - estimate.y()) - ring);
}

TEST(LongTermReward, AmongPlansThatGatherNothingTheOneEndingNearerTheWeakestTargetWins) {
  // Two targets 3 km away, north and south; the southern one is the weaker. Without the reward
  // every plan scores as the root: the search doubles to the maximum and flies the first
  // option (straight on). With it the doubling is the same, but the plan turns south.
  GeolocationPrediction problem =
      farInstance({{0.0, 3000.0, 0.0}, {0.0, -3000.0, 0.0}}, {1.0 / 100.0, 1.0 / 400.0});
  const TreeSearchOptions options = searchOptions(3, 2, true, true, 1);
  const auto without =
      ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(problem, Deadline::never());
  EXPECT_EQ(without.doublings, 2);
  EXPECT_FALSE(without.gains_information);
  for (const auto& step : without.controls) EXPECT_EQ(step[0], 0.0);

  problem.setLongTermReward(kDiscount);
  ASSERT_EQ(problem.longTermRewardPriorities().size(), 2u);
  EXPECT_NEAR(problem.longTermRewardPriorities()[0], 0.25, 1e-12);
  EXPECT_EQ(problem.longTermRewardPriorities()[1], 1.0);
  const auto with =
      ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(problem, Deadline::never());
  EXPECT_EQ(with.doublings, without.doublings);  // doubling reads the information only
  EXPECT_EQ(with.score, without.score);
  EXPECT_FALSE(with.gains_information);
  EXPECT_LT(with.controls.front()[0], 0.0) << "turns right, towards the weaker southern target";
  EXPECT_LT(distanceToRing(problem, with, 1), distanceToRing(problem, without, 1) - 100.0);
  EXPECT_GT(with.long_term_reward, problem.longTermReward(*problem.rollout(without.controls)));
  testing::expectSameAsBruteForce(testing::bruteForceWithDoubling(problem, 3, 2), with);

  // The same targets with the priors swapped: it turns north.
  GeolocationPrediction swapped =
      farInstance({{0.0, 3000.0, 0.0}, {0.0, -3000.0, 0.0}}, {1.0 / 400.0, 1.0 / 100.0});
  swapped.setLongTermReward(kDiscount);
  const auto north =
      ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(swapped, Deadline::never());
  EXPECT_GT(north.controls.front()[0], 0.0) << "turns left, towards the northern target";
}

TEST(LongTermReward, ValueFollowsTheFormula) {
  // One target 2 km east of a UAV 400 m up, options up to 30 deg: the ring's radius is
  // 400 tan 30 = 230.9 m, the step 30 m, so R = g gamma^((2000 - 230.9) / 30), g = 1.
  GeolocationPrediction problem = farInstance({{2000.0, 0.0, 0.0}}, {0.01});
  EXPECT_EQ(problem.longTermReward(problem.root()), 0.0);  // no reward set
  problem.setLongTermReward(kDiscount);
  const double ring = 400.0 * std::tan(degreesToRadians(30.0));
  EXPECT_NEAR(problem.longTermReward(problem.root()), std::pow(kDiscount, (2000.0 - ring) / 30.0),
              1e-12);
  // On the ring the term is 1; inside it the distance counts again.
  UavPose on_ring = problem.root().poses[0];
  on_ring.x = 2000.0 - ring;
  EXPECT_NEAR(problem.longTermViewTerm(0, on_ring, 0), 1.0, 1e-12);
  UavPose above = on_ring;
  above.x = 2000.0;
  EXPECT_NEAR(problem.longTermViewTerm(0, above, 0), std::pow(kDiscount, ring / 30.0), 1e-12);
  // A target level with the UAV is never seen: its term is 0.
  GeolocationPrediction level = farInstance({{2000.0, 0.0, 400.0}}, {0.01});
  level.setLongTermReward(kDiscount);
  EXPECT_EQ(level.longTermReward(level.root()), 0.0);
  // nullopt removes it.
  problem.setLongTermReward(std::nullopt);
  EXPECT_FALSE(problem.hasLongTermReward());
  EXPECT_TRUE(problem.longTermRewardPriorities().empty());
}

TEST(LongTermReward, DiscountIsValidated) {
  GeolocationPrediction problem = farInstance({{2000.0, 0.0, 0.0}}, {0.01});
  for (double bad : {0.0, 1.0, -0.5, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THROW(problem.setLongTermReward(bad), InvalidArgument) << bad;
    EXPECT_FALSE(problem.hasLongTermReward());
  }
  PlannerSettings settings;
  settings.long_term_reward.discount = 1.0;
  EXPECT_EQ(settings.validate(), "");  // off: the discount is not read
  settings.long_term_reward.enabled = true;
  EXPECT_NE(settings.validate().find("long_term_reward.discount"), std::string::npos);
  settings.long_term_reward.discount = 0.95;
  EXPECT_EQ(settings.validate(), "");
}

TEST(LongTermReward, OffByDefaultTheSearchIsUnchanged) {
  // Without a reward, every plan is the brute force's of before (no reward, -infinity).
  std::mt19937_64 random(31);
  for (int instance = 0; instance < 12; ++instance) {
    SCOPED_TRACE(instance);
    const GeolocationPrediction problem = withoutReward(rewardInstance(random, instance));
    EXPECT_FALSE(problem.hasLongTermReward());
    const auto plan =
        ExhaustiveTreeSearch<GeolocationPrediction>(searchOptions(2, 2, true, true, 1))
            .solve(problem, Deadline::never());
    testing::expectSameAsBruteForce(testing::bruteForceWithDoubling(problem, 2, 2), plan);
    EXPECT_EQ(plan.long_term_reward, -std::numeric_limits<double>::infinity());
  }
  EXPECT_FALSE(PlannerSettings().long_term_reward.enabled);
}

}  // namespace
}  // namespace igmpc
