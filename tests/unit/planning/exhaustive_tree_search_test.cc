// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "igmpc/planning/exhaustive_tree_search.h"
#include "igmpc/planning/strategy.h"
#include "planning_test_instances.h"

namespace igmpc {
namespace {

/// The best sequence found by rolling out every sequence of `decisions` joint options from the
/// root, independently of the tree search (first in lexicographic order on ties).
template <typename Problem>
struct BruteForceResult {
  std::optional<std::vector<int>> best;  ///< Joint option index per decision.
  double score = -std::numeric_limits<double>::infinity();
  double worst = std::numeric_limits<double>::infinity();
  int feasible = 0;
};

template <typename Problem>
std::vector<std::vector<typename Problem::Control>> jointOptions(const Problem& problem) {
  std::vector<std::vector<typename Problem::Control>> joints;
  std::vector<int> digits(problem.robotCount(), 0);
  while (true) {
    std::vector<typename Problem::Control> joint;
    for (int i = 0; i < problem.robotCount(); ++i) joint.push_back(problem.options(i)[digits[i]]);
    joints.push_back(joint);
    int i = problem.robotCount() - 1;
    while (i >= 0 && ++digits[i] == static_cast<int>(problem.options(i).size())) digits[i--] = 0;
    if (i < 0) break;
  }
  return joints;
}

template <typename Problem>
BruteForceResult<Problem> bruteForce(const Problem& problem, int decisions) {
  const auto joints = jointOptions(problem);
  const int count = static_cast<int>(joints.size());
  BruteForceResult<Problem> result;
  std::vector<int> sequence(decisions, 0);
  while (true) {
    std::vector<std::vector<typename Problem::Control>> controls;
    for (int index : sequence) controls.push_back(joints[index]);
    const auto node = problem.rollout(controls);
    if (node && problem.viable(*node)) {
      ++result.feasible;
      const double score = problem.score(*node);
      result.worst = std::min(result.worst, score);
      if (!result.best || score > result.score) {
        result.best = sequence;
        result.score = score;
      }
    }
    int d = decisions - 1;
    while (d >= 0 && ++sequence[d] == count) sequence[d--] = 0;
    if (d < 0) break;
  }
  return result;
}

template <typename Problem>
void expectSearchMatchesBruteForce(const Problem& problem, int decisions, int* exact_count,
                                   int* decisive_count) {
  TreeSearchOptions options;
  options.decisions = decisions;
  options.max_doublings = 0;
  const auto plan = ExhaustiveTreeSearch<Problem>(options).solve(problem, Deadline::never());
  const auto brute = bruteForce(problem, decisions);
  if (!brute.best) {
    EXPECT_EQ(plan.status, PlannerStatus::kInfeasible);
    return;
  }
  ++*exact_count;
  if (brute.score > brute.worst) ++*decisive_count;  // the choice of sequence mattered
  ASSERT_EQ(plan.status, PlannerStatus::kExactSolution);
  EXPECT_EQ(plan.score, brute.score);  // the same arithmetic, so bit for bit
  const auto joints = jointOptions(problem);
  ASSERT_EQ(plan.horizonSteps(), decisions);
  for (int d = 0; d < decisions; ++d) {
    EXPECT_EQ(plan.controls[d], joints[(*brute.best)[d]]) << "decision " << d;
  }
}

TEST(ExhaustiveTreeSearch, GeolocationEqualsBruteForceOnRandomInstances) {
  std::mt19937_64 random(2024);
  int exact = 0, decisive = 0;
  for (int instance = 0; instance < 150; ++instance) {
    const int uavs = 1 + instance % 2;
    const int targets = 1 + instance % 3;
    const int decisions = 1 + instance % 3;
    const Measure measure = instance % 2 == 0 ? Measure::kMinEigenvalue : Measure::kTrace;
    const auto problem = testing::randomGeolocationInstance(random, uavs, targets, measure);
    SCOPED_TRACE(instance);
    expectSearchMatchesBruteForce(problem, decisions, &exact, &decisive);
  }
  EXPECT_GE(exact, 100) << "too few feasible instances to prove anything";
  EXPECT_GE(decisive, 50) << "too few instances where the choice of sequence matters";
}

TEST(ExhaustiveTreeSearch, SplamEqualsBruteForceOnRandomInstances) {
  std::mt19937_64 random(7);
  const EkfSlam filter = testing::splamFilter(5.0);
  int exact = 0, decisive = 0;
  for (int instance = 0; instance < 110; ++instance) {
    const SlamBelief belief = testing::randomSlamBelief(random, 2 + instance % 4);
    const SplamPrediction problem(filter, belief, testing::splamOptions(),
                                  testing::splamSafeRegion(belief, 0.2),
                                  Objective(Measure::kTracePerRow, MatrixKind::kCovariance), 0.4);
    SCOPED_TRACE(instance);
    expectSearchMatchesBruteForce(problem, 1 + instance % 4, &exact, &decisive);
  }
  EXPECT_GE(exact, 100);
  EXPECT_GE(decisive, 50);
}

TEST(ExhaustiveTreeSearch, GreedyStrategyEqualsOneStepSearch) {
  std::mt19937_64 random(99);
  for (int instance = 0; instance < 40; ++instance) {
    const auto problem = testing::randomGeolocationInstance(random, 2, 3);
    PlannerSettings greedy;
    greedy.strategy = Strategy::kGreedy;
    greedy.horizon = 5;  // ignored by greedy
    greedy.max_doublings = 0;
    std::mt19937_64 unused(1);
    const auto greedy_plan =
        planWithStrategy(problem, greedy, std::span<const double>(), unused, Deadline::never());
    TreeSearchOptions one_step;
    one_step.decisions = 1;
    one_step.max_doublings = 0;
    const auto search_plan = ExhaustiveTreeSearch<GeolocationPrediction>(one_step).solve(
        problem, Deadline::never());
    EXPECT_EQ(greedy_plan.controls, search_plan.controls);
    EXPECT_EQ(greedy_plan.score, search_plan.score);
  }
}

TEST(ExhaustiveTreeSearch, HorizonDoublesWhenEveryTargetIsOutOfView) {
  std::mt19937_64 random(5);
  auto problem = testing::randomGeolocationInstance(random, 1, 1);
  // Put the only UAV 400 m from the target, flying away: nothing is in view within 3 decisions.
  UavParameters parameters;
  parameters.speed = 25.0;
  parameters.bank_limit = degreesToRadians(45.0);
  CameraParameters camera;
  GeolocationBelief belief;
  TargetBelief target;
  target.id = TargetId(0);
  target.information = Eigen::Matrix3d::Identity() * 0.01;
  belief.insert(target);
  UavPose far;
  far.x = -150.0;
  far.altitude = 80.0;
  far.heading = kPi;
  const GeolocationPrediction distant(
      {{UavModel(parameters), BearingElevationCamera(camera), {0.0, -0.5, 0.5}}}, {far}, belief,
      SafeRegion(), Objective(Measure::kMinEigenvalue, MatrixKind::kInformation), 1.0, 1);
  TreeSearchOptions options;
  options.decisions = 3;
  options.max_doublings = 3;
  const auto plan = ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(distant,
                                                                               Deadline::never());
  EXPECT_GT(plan.doublings, 0);
  EXPECT_EQ(plan.hold_steps, 1 << plan.doublings);
  EXPECT_EQ(plan.horizonSteps(), 3 * plan.hold_steps);
  // Each decision is held: consecutive pairs of steps share a control.
  for (int t = 0; t + 1 < plan.horizonSteps(); t += plan.hold_steps) {
    EXPECT_EQ(plan.controls[t], plan.controls[t + 1]);
  }
  // Without doubling the same search reports no information gained.
  options.max_doublings = 0;
  const auto single = ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(distant,
                                                                                 Deadline::never());
  EXPECT_FALSE(single.gains_information);
  EXPECT_EQ(single.doublings, 0);
}

TEST(ExhaustiveTreeSearch, ReachingTheDeadlineReturnsTheBestSoFar) {
  std::mt19937_64 random(11);
  const auto problem = testing::randomGeolocationInstance(random, 2, 3);
  TreeSearchOptions options;
  options.decisions = 6;  // 9^6 = 531441 sequences: far more than the budget allows
  options.max_doublings = 0;
  options.deadline_check_interval = 16;
  Deadline deadline;
  deadline.at = Clock::now();  // already passed
  const auto plan = ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(problem, deadline);
  EXPECT_EQ(plan.status, PlannerStatus::kTimeout);
  EXPECT_LT(plan.nodes_expanded, 100);
}

TEST(ExhaustiveTreeSearch, IsDeterministic) {
  std::mt19937_64 first_random(3), second_random(3);
  const auto first = testing::randomGeolocationInstance(first_random, 2, 3);
  const auto second = testing::randomGeolocationInstance(second_random, 2, 3);
  TreeSearchOptions options;
  options.decisions = 3;
  const auto a = ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(first,
                                                                            Deadline::never());
  const auto b = ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(second,
                                                                            Deadline::never());
  EXPECT_EQ(a.controls, b.controls);
  EXPECT_EQ(a.score, b.score);
  EXPECT_EQ(a.nodes_expanded, b.nodes_expanded);
}

}  // namespace
}  // namespace igmpc
