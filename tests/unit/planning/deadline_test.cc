// SPDX-License-Identifier: Apache-2.0
// Deadlines: the Deadline type, and how the exact search and the planner end at one. The search
// tests put the deadline exactly where they want it: a problem wrapper stalls at a chosen point
// until the deadline has passed, so the assertions are on statuses and plans, never on times.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <limits>
#include <optional>
#include <random>
#include <thread>

#include "igmpc/core/angles.h"
#include "igmpc/planning/exhaustive_tree_search.h"
#include "igmpc/planning/exhaustive_tree_search_impl.h"
#include "igmpc/planning/geolocation_planner.h"
#include "igmpc/planning/plan.h"
#include "planning_test_instances.h"

namespace igmpc {
namespace {

TEST(DurationOf, IsExactForOptionsAndCapsHugeOnesWithoutOverflow) {
  EXPECT_EQ(durationOf(1.5), std::chrono::milliseconds(1500));
  EXPECT_EQ(durationOf(0.0), Clock::duration::zero());
  // "No limit" options: the cap, 1e9 s, not a wrapped-around negative duration.
  EXPECT_EQ(durationOf(1e300), std::chrono::seconds(1'000'000'000));
  EXPECT_EQ(durationOf(std::numeric_limits<double>::infinity()),
            std::chrono::seconds(1'000'000'000));
  EXPECT_GT(Clock::now() + durationOf(1e300), Clock::now());
}

TEST(Deadline, InAndEarlierMoveByTheGivenSecondsAndNeverStaysNever) {
  const Deadline soon = Deadline::in(2.0);
  EXPECT_GT(soon.secondsLeft(), 1.5);
  EXPECT_LE(soon.secondsLeft(), 2.0);
  EXPECT_EQ(soon.at - soon.earlier(0.5).at, std::chrono::milliseconds(500));
  EXPECT_EQ(Deadline::in(1e9).at, Deadline::never().at);
  EXPECT_EQ(Deadline::never().earlier(5.0).at, Deadline::never().at);
}

TEST(Deadline, ACancelFlagPassesItWhateverTheTimeAndSurvivesEarlier) {
  std::atomic<bool> stop{false};
  const Deadline cancellable = Deadline::never().cancelledBy(&stop);
  EXPECT_FALSE(cancellable.passed());
  const Deadline timed = Deadline::in(100.0).cancelledBy(&stop).earlier(1.0);
  EXPECT_FALSE(timed.passed());
  stop = true;
  EXPECT_TRUE(cancellable.passed());
  EXPECT_TRUE(timed.passed());
  EXPECT_FALSE(Deadline::never().passed());
}

/// Where StalledPrediction waits for the deadline.
enum class Stall {
  kBuildingTables,  ///< In searchTables, before building them.
  kAtScore,         ///< At the `count`-th call of score() (prefixes, leaves, the greedy seed).
  kBeforeDoubling,  ///< In canObserveWithin for a horizon longer than the first.
};

/// A GeolocationPrediction that, at one chosen point of a search, waits until the deadline has
/// passed: the search then finds it passed from that point on, whatever the machine's speed.
class StalledPrediction {
 public:
  using Node = GeolocationPrediction::Node;
  using Control = GeolocationPrediction::Control;
  using SearchTables = GeolocationPrediction::SearchTables;

  StalledPrediction(const GeolocationPrediction& inner, const Deadline& deadline, Stall stall,
                    int count = 0)
      : inner_(inner), deadline_(deadline), stall_(stall), count_(count) {}

  int robotCount() const { return inner_.robotCount(); }
  std::span<const double> options(int robot) const { return inner_.options(robot); }
  const Node& root() const { return inner_.root(); }
  bool expand(const Node& parent, std::span<const double> joint, int hold, Node* child) const {
    return inner_.expand(parent, joint, hold, child);
  }
  bool viable(const Node& node) const { return inner_.viable(node); }
  double score(const Node& node) const {
    if (stall_ == Stall::kAtScore && ++scores_ == count_) waitForDeadline();
    return inner_.score(node);
  }
  SearchTables searchTables(int decisions, int hold, const Deadline& deadline) const {
    if (stall_ == Stall::kBuildingTables) waitForDeadline();
    return inner_.searchTables(decisions, hold, deadline);
  }
  bool canObserveWithin(int steps) const {
    if (stall_ == Stall::kBeforeDoubling && steps > first_horizon_steps_) waitForDeadline();
    return true;  // search every horizon
  }
  void setFirstHorizonSteps(int steps) { first_horizon_steps_ = steps; }
  int scoreCalls() const { return scores_; }

 private:
  void waitForDeadline() const {
    while (!deadline_.passed()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }

  const GeolocationPrediction& inner_;
  const Deadline& deadline_;
  Stall stall_;
  int count_;
  int first_horizon_steps_ = 0;
  mutable int scores_ = 0;
};

static_assert(HasSearchTables<StalledPrediction>);
static_assert(HasObservationReach<StalledPrediction>);

/// Long enough that the search reaches the stall point before it passes on any machine.
constexpr double kStallDeadline = 0.2;

/// One UAV in a 60 m box at 15 m/s: every sequence of 6 steps leaves the box, so only prefixes
/// are feasible.
GeolocationPrediction boxedInstance() {
  std::mt19937_64 random(3);
  const GeolocationPrediction free = testing::randomGeolocationInstance(random, 1, 1);
  WorkingArea box;
  box.min_corner = Eigen::Vector2d(-30.0, -30.0);
  box.max_corner = Eigen::Vector2d(30.0, 30.0);
  UavPose pose = free.root().poses[0];
  pose.x = 0.0;
  pose.y = 0.0;
  std::vector<TargetBelief> targets;
  TargetBelief target;
  target.id = TargetId(0);
  target.estimate = Eigen::Vector3d(10.0, 0.0, 0.0);
  target.information = Eigen::Matrix3d::Identity() * 0.01;
  return GeolocationPrediction(free.uavs(), {pose}, GeolocationBelief({target}),
                               SafeRegion(box, {}), free.objective(), free.stepSeconds(),
                               free.arcSamples());
}

TEST(ExhaustiveTreeSearch, TimeoutNeverReturnsAPrefixThatMayEndWithoutEscape) {
  const GeolocationPrediction boxed = boxedInstance();
  TreeSearchOptions options;
  options.decisions = 6;
  options.max_doublings = 0;
  options.deadline_check_interval = 1;
  const Plan<double> complete =
      ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(boxed, Deadline::never());
  ASSERT_EQ(complete.status, PlannerStatus::kInfeasible);
  ASSERT_FALSE(complete.empty());  // the best prefix, flown when the whole tree was searched
  ASSERT_LT(complete.horizonSteps(), options.decisions);

  // The search scores nodes of the greedy seed (which keeps no prefix) first, then those of
  // the tree (prefixes): stall at its last score, when prefixes have been kept.
  const StalledPrediction counting(boxed, Deadline::never(), Stall::kAtScore, -1);
  ExhaustiveTreeSearch<StalledPrediction>(options).solve(counting, Deadline::never());
  ASSERT_GT(counting.scoreCalls(), 2);
  const Deadline deadline = Deadline::in(kStallDeadline);
  const StalledPrediction stalled(boxed, deadline, Stall::kAtScore, counting.scoreCalls());
  const Plan<double> plan =
      ExhaustiveTreeSearch<StalledPrediction>(options).solve(stalled, deadline);
  EXPECT_EQ(plan.status, PlannerStatus::kTimeout);
  EXPECT_TRUE(plan.empty()) << plan.horizonSteps() << " steps";
}

TEST(ExhaustiveTreeSearch, TimeoutMidSearchReturnsTheViableIncumbent) {
  TreeSearchOptions options;
  options.decisions = 4;
  options.max_doublings = 0;
  options.deadline_check_interval = 1;
  // The greedy seed scores at most 9 joint options per decision before the tree search.
  const int greedy_scores = options.decisions * 9;
  // The first random instance whose search ends exact and scores well beyond the greedy seed.
  std::optional<GeolocationPrediction> problem;
  int scores = 0;
  for (std::uint64_t seed = 17; seed < 60 && !problem; ++seed) {
    std::mt19937_64 random(seed);
    GeolocationPrediction candidate = testing::randomGeolocationInstance(random, 2, 3);
    const StalledPrediction counting(candidate, Deadline::never(), Stall::kAtScore, -1);
    const Plan<double> complete =
        ExhaustiveTreeSearch<StalledPrediction>(options).solve(counting, Deadline::never());
    scores = counting.scoreCalls();
    if (complete.status == PlannerStatus::kExactSolution && scores > 2 * greedy_scores) {
      problem.emplace(std::move(candidate));
    }
  }
  ASSERT_TRUE(problem.has_value());
  const Deadline deadline = Deadline::in(kStallDeadline);
  // Halfway through the tree search: the greedy seed has set an incumbent.
  const StalledPrediction stalled(*problem, deadline, Stall::kAtScore,
                                  (greedy_scores + scores) / 2);
  const Plan<double> plan =
      ExhaustiveTreeSearch<StalledPrediction>(options).solve(stalled, deadline);
  EXPECT_EQ(plan.status, PlannerStatus::kTimeout);
  ASSERT_EQ(plan.horizonSteps(), options.decisions);
  const auto leaf = problem->rollout(plan.controls);
  ASSERT_TRUE(leaf.has_value());
  EXPECT_TRUE(problem->viable(*leaf));
  EXPECT_EQ(problem->score(*leaf), plan.score);
}

TEST(ExhaustiveTreeSearch, DeadlinePassingWhileBuildingTablesEndsWithoutAPlan) {
  std::mt19937_64 random(5);
  const GeolocationPrediction problem = testing::randomGeolocationInstance(random, 3, 3);
  Deadline passed;
  passed.at = Clock::now() - std::chrono::seconds(1);
  EXPECT_FALSE(problem.searchTables(5, 1, passed).valid());
  EXPECT_TRUE(problem.searchTables(5, 1, Deadline::never()).valid());

  TreeSearchOptions options;
  options.decisions = 5;
  options.max_doublings = 2;
  const Deadline deadline = Deadline::in(kStallDeadline);
  const StalledPrediction stalled(problem, deadline, Stall::kBuildingTables);
  const Plan<double> plan =
      ExhaustiveTreeSearch<StalledPrediction>(options).solve(stalled, deadline);
  EXPECT_EQ(plan.status, PlannerStatus::kTimeout);
  EXPECT_TRUE(plan.empty());
  EXPECT_EQ(plan.nodes_expanded, 0);  // not node by node instead
}

TEST(ExhaustiveTreeSearch, NoDoublingStartsOnceTheDeadlineHasPassed) {
  // One UAV 150 m from the only target, flying away: nothing is gained at the first horizon.
  UavParameters parameters;
  parameters.speed = 25.0;
  parameters.bank_limit = degreesToRadians(45.0);
  TargetBelief target;
  target.id = TargetId(0);
  target.information = Eigen::Matrix3d::Identity() * 0.01;
  UavPose far;
  far.x = -150.0;
  far.altitude = 80.0;
  far.heading = kPi;
  const GeolocationPrediction distant(
      {{UavModel(parameters), BearingElevationCamera(CameraParameters()), {0.0, -0.5, 0.5}}}, {far},
      GeolocationBelief({target}), SafeRegion(),
      Objective(Measure::kMinEigenvalue, MatrixKind::kInformation), 1.0, 1);
  TreeSearchOptions options;
  options.decisions = 3;
  options.max_doublings = 0;
  const Plan<double> first =
      ExhaustiveTreeSearch<GeolocationPrediction>(options).solve(distant, Deadline::never());
  ASSERT_EQ(first.status, PlannerStatus::kExactSolution);
  ASSERT_FALSE(first.gains_information);

  options.max_doublings = 3;
  const Deadline deadline = Deadline::in(kStallDeadline);
  StalledPrediction stalled(distant, deadline, Stall::kBeforeDoubling);
  stalled.setFirstHorizonSteps(options.decisions);
  const Plan<double> plan =
      ExhaustiveTreeSearch<StalledPrediction>(options).solve(stalled, deadline);
  EXPECT_EQ(plan.status, PlannerStatus::kTimeout);
  EXPECT_EQ(plan.doublings, 0);
  EXPECT_EQ(plan.hold_steps, 1);
  EXPECT_EQ(plan.controls, first.controls);  // the first horizon's full plan
}

/// A planner with the UAVs, area and timing of `problem`, horizon 4.
GeolocationPlannerConfig plannerConfigOf(const GeolocationPrediction& problem) {
  GeolocationPlannerConfig config;
  config.uavs = problem.uavs();
  config.fixed_rolls.assign(config.uavs.size(), 0.0);
  config.area = problem.safeRegion().area();
  config.safety_distance = 5.0;
  config.step_seconds = problem.stepSeconds();
  config.arc_samples = problem.arcSamples();
  config.settings.horizon = 4;
  return config;
}

TEST(GeolocationPlanner, PassedDeadlineStillFliesAFeasibleStepAndSaysTimeout) {
  std::mt19937_64 random(9);
  const GeolocationPrediction problem = testing::randomGeolocationInstance(random, 2, 3);
  const GeolocationPlanner planner(plannerConfigOf(problem));
  const GeolocationBelief belief = problem.rootBelief();
  Deadline passed;
  passed.at = Clock::now() - std::chrono::seconds(1);
  const GeolocationPlanningResult result =
      planner.plan(problem.root().poses, belief,
                   Objective(Measure::kMinEigenvalue, MatrixKind::kInformation), random, passed);
  EXPECT_EQ(result.plan.status, PlannerStatus::kTimeout);
  ASSERT_FALSE(result.plan.empty());
  EXPECT_TRUE(planner.feasibleStep(problem.root().poses, belief,
                                   planner.firstControls(result, problem.root().poses)));
}

TEST(GeolocationPlanner, AStopRequestEndsPlanningAsADeadlineDoes) {
  // A process asked to stop (SIGTERM) plans no further: with the flag raised the planner
  // answers at once with a feasible step and says timeout, with no deadline of time at all.
  std::mt19937_64 random(9);
  const GeolocationPrediction problem = testing::randomGeolocationInstance(random, 2, 3);
  const GeolocationPlanner planner(plannerConfigOf(problem));
  const GeolocationBelief belief = problem.rootBelief();
  const Objective objective(Measure::kMinEigenvalue, MatrixKind::kInformation);
  std::atomic<bool> stop{false};
  const GeolocationPlanningResult searched = planner.plan(
      problem.root().poses, belief, objective, random, Deadline::never().cancelledBy(&stop));
  EXPECT_NE(searched.plan.status, PlannerStatus::kTimeout);
  stop = true;
  const GeolocationPlanningResult stopped = planner.plan(
      problem.root().poses, belief, objective, random, Deadline::never().cancelledBy(&stop));
  EXPECT_EQ(stopped.plan.status, PlannerStatus::kTimeout);
  ASSERT_FALSE(stopped.plan.empty());
  EXPECT_TRUE(planner.feasibleStep(problem.root().poses, belief,
                                   planner.firstControls(stopped, problem.root().poses)));
}

}  // namespace
}  // namespace igmpc
