// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "igmpc/planning/exhaustive_tree_search.h"
#include "igmpc/planning/geolocation_prediction.h"
#include "planning_test_instances.h"
#include "search_instances.h"

namespace igmpc {
namespace {

using testing::expectSamePlan;
using testing::measureNumber;
using testing::searchOptions;

/// Branch and bound against the plain tree expanded node by node (the reference EETS).
struct Comparison {
  int instances = 0;
  int pruned = 0;      ///< Branch and bound expanded fewer nodes.
  int tied = 0;        ///< More than one viable leaf reached the best score.
  int doubled = 0;     ///< The plan came after a horizon doubling.
  int infeasible = 0;  ///< No viable full-depth plan: the best prefix was returned.
};

/// Viable leaves with the best score, by rolling out every sequence (small trees only).
int bestLeafCount(const GeolocationPrediction& problem, const Plan<double>& plan) {
  if (plan.status != PlannerStatus::kExactSolution) return 0;
  const int decisions = static_cast<int>(plan.options.size());
  std::vector<std::vector<double>> joints;
  std::vector<int> digits(problem.robotCount(), 0);
  while (true) {
    std::vector<double> joint;
    for (int i = 0; i < problem.robotCount(); ++i) joint.push_back(problem.options(i)[digits[i]]);
    joints.push_back(joint);
    int i = problem.robotCount() - 1;
    while (i >= 0 && ++digits[i] == static_cast<int>(problem.options(i).size())) digits[i--] = 0;
    if (i < 0) break;
  }
  int count = 0;
  std::vector<int> sequence(decisions, 0);
  while (true) {
    std::vector<std::vector<double>> controls;
    for (int index : sequence) {
      for (int s = 0; s < plan.hold_steps; ++s) controls.push_back(joints[index]);
    }
    const auto node = problem.rollout(controls);
    if (node && problem.score(*node) == plan.score && problem.viable(*node)) ++count;
    int d = decisions - 1;
    while (d >= 0 && ++sequence[d] == static_cast<int>(joints.size())) sequence[d--] = 0;
    if (d < 0) break;
  }
  return count;
}

void compare(const GeolocationPrediction& problem, int decisions, int max_doublings,
             Comparison* comparison, bool count_ties) {
  const auto reference = ExhaustiveTreeSearch<GeolocationPrediction>(
                             searchOptions(decisions, max_doublings, false, false, 1))
                             .solve(problem, Deadline::never());
  const auto bounded = ExhaustiveTreeSearch<GeolocationPrediction>(
                           searchOptions(decisions, max_doublings, true, true, 1))
                           .solve(problem, Deadline::never());
  expectSamePlan(reference, bounded);
  ++comparison->instances;
  if (bounded.nodes_expanded < reference.nodes_expanded) ++comparison->pruned;
  if (reference.doublings > 0) ++comparison->doubled;
  if (reference.status == PlannerStatus::kInfeasible) ++comparison->infeasible;
  if (count_ties && bestLeafCount(problem, reference) > 1) ++comparison->tied;
}

TEST(BranchAndBound, EqualsTheExhaustiveTreeOnRandomInstances) {
  std::mt19937_64 random(606);
  Comparison comparison;
  for (int instance = 0; instance < 240; ++instance) {
    SCOPED_TRACE(instance);
    const Measure measure = measureNumber(instance);
    const int uavs = 1 + instance % 3;
    const int targets = 1 + (instance / 3) % 4;
    const int decisions = uavs == 3 ? 1 + instance % 2 : 1 + instance % 4;
    const bool spread = instance % 2 == 1;
    const auto problem = spread
                             ? testing::spreadGeolocationInstance(random, uavs, targets, measure)
                             : testing::randomGeolocationInstance(random, uavs, targets, measure);
    compare(problem, decisions, spread ? 2 : 0, &comparison, uavs < 3 && decisions <= 3);
  }
  EXPECT_EQ(comparison.instances, 240);
  RecordProperty("pruned", comparison.pruned);
  RecordProperty("tied", comparison.tied);
  RecordProperty("doubled", comparison.doubled);
  RecordProperty("infeasible", comparison.infeasible);
  EXPECT_GE(comparison.pruned, 80) << "branch and bound should skip nodes on many instances";
  EXPECT_GE(comparison.tied, 50) << "too few instances exercise the tie rule";
  EXPECT_GE(comparison.doubled, 40) << "too few instances exercise horizon doubling";
  EXPECT_GE(comparison.infeasible, 20) << "too few instances exercise the best-prefix fallback";
}

TEST(BranchAndBound, DoublesTheHorizonAsTheBruteForceDoes) {
  // Out-of-reach horizons are skipped without a search (canObserveWithin): the plan must still be
  // the one an independent brute force with doubling finds.
  std::mt19937_64 random(4242);
  int doubled = 0;
  for (int instance = 0; instance < 40; ++instance) {
    SCOPED_TRACE(instance);
    const int uavs = 1 + instance % 2;
    const int decisions = 2 + instance % 2;
    const auto problem =
        testing::spreadGeolocationInstance(random, uavs, 2, measureNumber(instance));
    const auto brute = testing::bruteForceWithDoubling(problem, decisions, 3);
    const auto plan =
        ExhaustiveTreeSearch<GeolocationPrediction>(searchOptions(decisions, 3, true, true, 1))
            .solve(problem, Deadline::never());
    testing::expectSameAsBruteForce(brute, plan);
    if (brute.status == PlannerStatus::kExactSolution && brute.doublings > 0) ++doubled;
  }
  EXPECT_GE(doubled, 10);
}

TEST(BranchAndBound, LargeTeamsExpandChildrenAgainRatherThanStoreThem) {
  // 6 UAVs with 3 options: 729 joint options per level, above what a level stores.
  // Instances where some joint plan ends with every UAV's loiter clear (most do; with six UAVs
  // one borderline loiter can fall either way between compilers).
  std::mt19937_64 random(66);
  int solved = 0;
  for (int instance = 0; instance < 10 && solved < 2; ++instance) {
    SCOPED_TRACE(instance);
    const auto problem =
        testing::spreadGeolocationInstance(random, 6, 3, measureNumber(solved), 2000.0);
    const auto reference =
        ExhaustiveTreeSearch<GeolocationPrediction>(searchOptions(2, 0, false, true, 1))
            .solve(problem, Deadline::never());
    if (reference.status != PlannerStatus::kExactSolution) continue;
    const auto bounded =
        ExhaustiveTreeSearch<GeolocationPrediction>(searchOptions(2, 0, true, true, 1))
            .solve(problem, Deadline::never());
    expectSamePlan(reference, bounded);
    ++solved;
  }
  EXPECT_EQ(solved, 2);
}

TEST(BranchAndBound, EqualsTheExhaustiveTreeWhenNoPlanIsFeasible) {
  std::mt19937_64 random(12);
  Comparison comparison;
  for (int instance = 0; instance < 20; ++instance) {
    SCOPED_TRACE(instance);
    const auto problem =
        testing::boxedInInstance(random, 1 + instance % 2, measureNumber(instance));
    compare(problem, 4 + instance % 2, 0, &comparison, false);
  }
  EXPECT_EQ(comparison.infeasible, 20);
}

TEST(BranchAndBound, PaperSizedInstancesAgreeAndPrune) {
  // n = 2, N = 5: 59049 sequences per search, the size of the paper's geolocation planning.
  std::mt19937_64 random(31);
  std::int64_t reference_nodes = 0, bounded_nodes = 0;
  for (int instance = 0; instance < 6; ++instance) {
    SCOPED_TRACE(instance);
    const auto problem = testing::spreadGeolocationInstance(random, 2, 3, Measure::kMinEigenvalue);
    const auto reference =
        ExhaustiveTreeSearch<GeolocationPrediction>(searchOptions(5, 1, false, true, 1))
            .solve(problem, Deadline::never());
    const auto bounded =
        ExhaustiveTreeSearch<GeolocationPrediction>(searchOptions(5, 1, true, true, 1))
            .solve(problem, Deadline::never());
    expectSamePlan(reference, bounded);
    reference_nodes += reference.nodes_expanded;
    bounded_nodes += bounded.nodes_expanded;
  }
  EXPECT_LT(bounded_nodes * 2, reference_nodes) << "expected at least half the nodes skipped";
}

/// Every node of the tree, through the tables: the bound is at least the best leaf below it.
void expectBoundsHold(const GeolocationPrediction& problem, int decisions, int hold, int* checked,
                      int* dead) {
  const GeolocationPrediction::SearchTables tables = problem.searchTables(decisions, hold);
  ASSERT_TRUE(tables.valid());
  const int robots = problem.robotCount();
  // Returns the best leaf score below `node` (-infinity if none), checking the bound on the way.
  std::function<double(const GeolocationPrediction::Node&, int, const std::vector<int>&)> best;
  best = [&](const GeolocationPrediction::Node& node, int depth,
             const std::vector<int>& sequences) -> double {
    if (depth == decisions) return problem.score(node);
    double below = -std::numeric_limits<double>::infinity();
    testing::forEachChild(
        problem, tables, node, depth, sequences,
        [&](const GeolocationPrediction::Node& child, const std::vector<int>& next) {
          below = std::max(below, best(child, depth + 1, next));
        });
    if (depth > 0) {
      const double bound = tables.upperBound(node, depth, sequences);
      EXPECT_GE(bound, below) << "depth " << depth;
      ++*checked;
      if (below == -std::numeric_limits<double>::infinity()) {
        ++*dead;
        EXPECT_EQ(bound, -std::numeric_limits<double>::infinity())
            << "a dead subtree should be bounded by -infinity when a UAV cannot go on";
      }
    }
    return below;
  };
  best(problem.root(), 0, std::vector<int>(robots, 0));
}

TEST(BranchAndBound, UpperBoundIsAtLeastEveryLeafBelow) {
  std::mt19937_64 random(77);
  int checked = 0, dead = 0;
  for (int instance = 0; instance < 150; ++instance) {
    SCOPED_TRACE(instance);
    const Measure measure = measureNumber(instance);
    const int uavs = 1 + instance % 2;
    const auto problem = instance % 3 == 0 ? testing::boxedInInstance(random, 1, measure)
                         : instance % 3 == 1
                             ? testing::randomGeolocationInstance(random, uavs, 3, measure)
                             : testing::spreadGeolocationInstance(random, uavs, 3, measure);
    expectBoundsHold(problem, 3, 1 + instance % 2, &checked, &dead);
  }
  RecordProperty("checked", checked);
  RecordProperty("dead", dead);
  EXPECT_GT(checked, 3000);
  EXPECT_GT(dead, 0);
}

TEST(BranchAndBound, TablesExpandExactlyAsNodeByNode) {
  std::mt19937_64 random(5);
  std::uniform_int_distribution<int> option(0, 2);
  int compared = 0;
  for (int instance = 0; instance < 40; ++instance) {
    SCOPED_TRACE(instance);
    const int uavs = 1 + instance % 3;
    const int hold = 1 + instance % 3;
    const auto problem =
        instance % 2 == 0
            ? testing::randomGeolocationInstance(random, uavs, 4, measureNumber(instance))
            : testing::spreadGeolocationInstance(random, uavs, 4, measureNumber(instance));
    const GeolocationPrediction::SearchTables tables = problem.searchTables(4, hold);
    for (int sample = 0; sample < 20; ++sample) {
      GeolocationPrediction::Node by_node = problem.root(), by_table = problem.root();
      std::vector<int> sequences(uavs, 0);
      for (int depth = 0; depth < 4; ++depth) {
        std::vector<double> joint;
        for (int i = 0; i < uavs; ++i) {
          const int c = option(random);
          joint.push_back(problem.options(i)[c]);
          sequences[i] = sequences[i] * 3 + c;
        }
        GeolocationPrediction::Node next_by_node, next_by_table;
        const bool feasible = problem.expand(by_node, joint, hold, &next_by_node);
        ASSERT_EQ(feasible, tables.expand(by_table, depth, sequences, &next_by_table));
        if (!feasible) break;
        ++compared;
        for (int i = 0; i < uavs; ++i) {
          EXPECT_EQ(next_by_node.poses[i].x, next_by_table.poses[i].x);
          EXPECT_EQ(next_by_node.poses[i].y, next_by_table.poses[i].y);
          EXPECT_EQ(next_by_node.poses[i].heading, next_by_table.poses[i].heading);
          EXPECT_EQ(next_by_node.poses[i].roll, next_by_table.poses[i].roll);
        }
        for (int j = 0; j < problem.targetCount(); ++j) {
          EXPECT_EQ(next_by_node.information[j], next_by_table.information[j]);
        }
        EXPECT_EQ(next_by_node.observations, next_by_table.observations);
        EXPECT_EQ(problem.score(next_by_node), problem.score(next_by_table));
        by_node = next_by_node;
        by_table = next_by_table;
      }
    }
  }
  EXPECT_GT(compared, 1000);
}

TEST(BranchAndBound, WithoutTablesTheOptionChangesNothing) {
  // SPLAM has no search tables: branch and bound falls back to the plain tree.
  std::mt19937_64 random(8);
  const EkfSlam filter = testing::splamFilter(5.0);
  for (int instance = 0; instance < 10; ++instance) {
    const SlamBelief belief = testing::randomSlamBelief(random, 4);
    const SplamPrediction problem(filter, belief, testing::splamOptions(),
                                  testing::splamSafeRegion(belief, 0.2),
                                  Objective(Measure::kTracePerRow, MatrixKind::kCovariance), 0.4);
    const auto plain = ExhaustiveTreeSearch<SplamPrediction>(searchOptions(4, 1, false, false, 1))
                           .solve(problem, Deadline::never());
    const auto bounded = ExhaustiveTreeSearch<SplamPrediction>(searchOptions(4, 1, true, true, 1))
                             .solve(problem, Deadline::never());
    expectSamePlan(plain, bounded);
    EXPECT_EQ(plain.nodes_expanded, bounded.nodes_expanded);
  }
}

}  // namespace
}  // namespace igmpc
