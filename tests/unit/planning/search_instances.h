// SPDX-License-Identifier: Apache-2.0
#pragma once

// Planning instances and helpers for the search tests beside the lead's planning_test_instances.h:
// instances spread wide enough that some targets are out of reach (exact ties, exact bounds),
// instances boxed in so no plan is feasible, and plan comparison.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "igmpc/core/angles.h"
#include "igmpc/planning/exhaustive_tree_search.h"
#include "igmpc/planning/geolocation_prediction.h"
#include "planning_test_instances.h"

namespace igmpc::testing {

inline Measure measureNumber(int k) {
  constexpr Measure kMeasures[] = {Measure::kMinEigenvalue, Measure::kTrace,
                                   Measure::kMaxEigenvalue, Measure::kLogDeterminant,
                                   Measure::kTracePerRow};
  return kMeasures[k % 5];
}

/// A UAV of the search instances: `speed` [m/s], bank limit 45 deg, roll rate 60 deg a step, a
/// camera of 20 deg half field of view, roll options 0 and +/-30 deg.
inline PlanningUav searchUav(double speed) {
  UavParameters parameters;
  parameters.speed = speed;
  parameters.bank_limit = degreesToRadians(45.0);
  parameters.roll_rate_limit = degreesToRadians(60.0);
  CameraParameters camera;
  camera.half_field_of_view = degreesToRadians(20.0);
  return {UavModel(parameters),
          BearingElevationCamera(camera),
          {0.0, degreesToRadians(-30.0), degreesToRadians(30.0)}};
}

/// UAVs up to 250 m from the targets with the paper's narrow camera: many targets cannot be seen
/// within the horizon, so many sequences tie and many bounds are exact.
inline GeolocationPrediction spreadGeolocationInstance(std::mt19937_64& random, int uavs,
                                                       int targets, Measure measure,
                                                       double area_half_width = 400.0) {
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  GeolocationBelief belief;
  for (int j = 0; j < targets; ++j) {
    TargetBelief target;
    target.id = TargetId(j);
    target.estimate = Eigen::Vector3d(120.0 * uniform(random), 120.0 * uniform(random), 0.0);
    const double horizontal = 10.0 + 5.0 * (1.0 + uniform(random));
    Eigen::Matrix3d covariance =
        Eigen::Vector3d(horizontal * horizontal,
                        horizontal * horizontal * (1.0 + 0.5 * uniform(random)), 25.0)
            .asDiagonal();
    covariance(0, 1) = covariance(1, 0) = 0.3 * horizontal * horizontal * uniform(random);
    target.information = covariance.inverse();
    belief.insert(target);
  }
  std::vector<PlanningUav> planning;
  std::vector<UavPose> poses;
  for (int i = 0; i < uavs; ++i) {
    planning.push_back(searchUav(25.0 + 5.0 * uniform(random)));
    UavPose pose;
    pose.x = 250.0 * uniform(random);
    pose.y = 250.0 * uniform(random);
    pose.altitude = 100.0 + 30.0 * i;
    pose.heading = kPi * uniform(random);
    pose.roll = degreesToRadians(30.0) * std::round(uniform(random));
    poses.push_back(pose);
  }
  std::vector<NoGoZone> zones;
  for (const TargetBelief& target : belief.targets()) {
    zones.push_back(NoGoZone::fromCovariance(target.id, target.estimate.head<2>(),
                                             target.covariance().topLeftCorner<2, 2>(), 10.0));
  }
  WorkingArea area;
  area.min_corner = Eigen::Vector2d::Constant(-area_half_width);
  area.max_corner = Eigen::Vector2d::Constant(area_half_width);
  return GeolocationPrediction(std::move(planning), std::move(poses), belief,
                               SafeRegion(area, std::move(zones)),
                               Objective(measure, MatrixKind::kInformation), 1.0, 3);
}

/// One UAV flying straight at the boundary of a small area: no sequence of `decisions` keeps it
/// inside, so the search ends infeasible with the best of the longest feasible prefixes.
inline GeolocationPrediction boxedInInstance(std::mt19937_64& random, int uavs, Measure measure) {
  GeolocationPrediction wide = spreadGeolocationInstance(random, uavs, 2, measure);
  std::vector<UavPose> poses = wide.root().poses;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    poses[i].x = 20.0 * static_cast<double>(i);
    poses[i].y = 0.0;
    poses[i].heading = 0.0;
    poses[i].roll = 0.0;
  }
  GeolocationBelief belief;
  for (int j = 0; j < wide.targetCount(); ++j) {
    TargetBelief target;
    target.id = TargetId(j);
    target.estimate = wide.estimates()[j];
    target.information = wide.root().information[j];
    belief.insert(target);
  }
  WorkingArea area;
  area.min_corner = Eigen::Vector2d(-100.0, -100.0);
  area.max_corner = Eigen::Vector2d(95.0, 100.0);
  return GeolocationPrediction(wide.uavs(), poses, belief, SafeRegion(area, {}), wide.objective(),
                               1.0, 3);
}

/// Calls `visit(child, sequences)` for every feasible child of `node` at `depth` through
/// `tables`: one per joint option of the robots, each robot's option sequence extended by its
/// option (the encoding SearchTables::expand takes).
template <typename Visit>
void forEachChild(const GeolocationPrediction& problem,
                  const GeolocationPrediction::SearchTables& tables,
                  const GeolocationPrediction::Node& node, int depth,
                  const std::vector<int>& sequences, const Visit& visit) {
  const int robots = problem.robotCount();
  std::vector<int> counts;
  int joints = 1;
  for (int i = 0; i < robots; ++i) {
    counts.push_back(static_cast<int>(problem.options(i).size()));
    joints *= counts.back();
  }
  for (int joint = 0; joint < joints; ++joint) {
    std::vector<int> next = sequences;
    for (int i = robots - 1, rest = joint; i >= 0; --i) {
      next[i] = sequences[i] * counts[i] + rest % counts[i];
      rest /= counts[i];
    }
    GeolocationPrediction::Node child;
    if (tables.expand(node, depth, next, &child)) visit(child, next);
  }
}

inline TreeSearchOptions searchOptions(int decisions, int max_doublings, bool branch_and_bound,
                                       bool tables, int threads) {
  TreeSearchOptions options;
  options.decisions = decisions;
  options.max_doublings = max_doublings;
  options.branch_and_bound = branch_and_bound;
  options.search_tables = tables;
  options.threads = threads;
  return options;
}

/// Every sequence rolled out on its own, with the search's doubling, viability and tie rules: an
/// independent reference for horizon doubling (infeasible searches return an empty plan). With a
/// problem's tie-break (HasTieBreak), plans and the doubling rule are lexicographic on (score,
/// tie-break score); with a long-term reward (HasLongTermReward), plans are ranked by it third,
/// and the doubling rule ignores it.
template <typename Problem>
Plan<typename Problem::Control> bruteForceWithDoubling(const Problem& problem, int decisions,
                                                       int max_doublings) {
  using Control = typename Problem::Control;
  std::vector<std::vector<Control>> joints;
  std::vector<int> digits(problem.robotCount(), 0);
  while (true) {
    std::vector<Control> joint;
    for (int i = 0; i < problem.robotCount(); ++i) joint.push_back(problem.options(i)[digits[i]]);
    joints.push_back(joint);
    int i = problem.robotCount() - 1;
    while (i >= 0 && ++digits[i] == static_cast<int>(problem.options(i).size())) digits[i--] = 0;
    if (i < 0) break;
  }
  const double root_score = problem.score(problem.root());
  bool tie_break = false;
  auto tieOf = [&](const typename Problem::Node& node) {
    if constexpr (HasTieBreak<Problem>) {
      if (problem.hasTieBreak()) return problem.tieBreakScore(node);
    }
    return 0.0;
  };
  if constexpr (HasTieBreak<Problem>) tie_break = problem.hasTieBreak();
  const double root_tie = tieOf(problem.root());
  bool reward = false;
  auto rewardOf = [&](const typename Problem::Node& node) {
    if constexpr (HasLongTermReward<Problem>) {
      if (problem.hasLongTermReward()) return problem.longTermReward(node);
    }
    return 0.0;
  };
  if constexpr (HasLongTermReward<Problem>) reward = problem.hasLongTermReward();
  Plan<Control> plan;
  for (int doubling = 0, hold = 1; doubling <= max_doublings; ++doubling, hold *= 2) {
    plan = Plan<Control>();
    plan.hold_steps = hold;
    plan.doublings = doubling;
    bool any_gain = false, found = false;
    std::vector<int> sequence(decisions, 0);
    while (true) {
      std::vector<std::vector<Control>> controls;
      for (int index : sequence) {
        for (int s = 0; s < hold; ++s) controls.push_back(joints[index]);
      }
      const auto node = problem.rollout(controls);
      if (node) {
        const double score = problem.score(*node);
        const double tie = tieOf(*node);
        const double value = rewardOf(*node);
        any_gain = any_gain || score > root_score || (score == root_score && tie > root_tie);
        const bool better = !found || score > plan.score ||
                            (score == plan.score &&
                             (tie > plan.tie_break_score ||
                              (tie == plan.tie_break_score && value > plan.long_term_reward)));
        if (better && problem.viable(*node)) {
          found = true;
          plan.score = score;
          plan.tie_break_score = tie;
          plan.long_term_reward = value;
          plan.controls = controls;
        }
      }
      int d = decisions - 1;
      while (d >= 0 && ++sequence[d] == static_cast<int>(joints.size())) sequence[d--] = 0;
      if (d < 0) break;
    }
    plan.status = found ? PlannerStatus::kExactSolution : PlannerStatus::kInfeasible;
    plan.gains_information =
        found &&
        (plan.score > root_score || (plan.score == root_score && plan.tie_break_score > root_tie));
    if (!tie_break) plan.tie_break_score = -std::numeric_limits<double>::infinity();
    if (!reward) plan.long_term_reward = -std::numeric_limits<double>::infinity();
    if (plan.gains_information || any_gain) break;
  }
  return plan;
}

/// The search's plan against bruteForceWithDoubling's (which rolls out full sequences only, so it
/// has no prefix plan when none is feasible, nor options).
template <typename Control>
void expectSameAsBruteForce(const Plan<Control>& brute, const Plan<Control>& plan) {
  ASSERT_EQ(plan.status == PlannerStatus::kExactSolution,
            brute.status == PlannerStatus::kExactSolution);
  if (brute.status != PlannerStatus::kExactSolution) return;
  EXPECT_EQ(plan.doublings, brute.doublings);
  EXPECT_EQ(plan.hold_steps, brute.hold_steps);
  EXPECT_EQ(plan.controls, brute.controls);
  EXPECT_EQ(plan.score, brute.score);
  EXPECT_EQ(plan.tie_break_score, brute.tie_break_score);
  EXPECT_EQ(plan.long_term_reward, brute.long_term_reward);
  EXPECT_EQ(plan.gains_information, brute.gains_information);
}

/// Every field of the plan but the node count, bit for bit.
template <typename Control>
void expectSamePlan(const Plan<Control>& expected, const Plan<Control>& actual) {
  EXPECT_EQ(expected.status, actual.status);
  EXPECT_EQ(expected.controls, actual.controls);
  EXPECT_EQ(expected.options, actual.options);
  EXPECT_EQ(expected.hold_steps, actual.hold_steps);
  EXPECT_EQ(expected.doublings, actual.doublings);
  EXPECT_EQ(expected.gains_information, actual.gains_information);
  if (std::isnan(expected.score)) {
    EXPECT_TRUE(std::isnan(actual.score));
  } else {
    EXPECT_EQ(expected.score, actual.score);
  }
  if (expected.status != PlannerStatus::kInfeasible) {
    EXPECT_EQ(expected.tie_break_score, actual.tie_break_score);
    EXPECT_EQ(expected.long_term_reward, actual.long_term_reward);
  }
}

}  // namespace igmpc::testing
