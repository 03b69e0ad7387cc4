// SPDX-License-Identifier: Apache-2.0
#include "igmpc/refine/ipopt_geolocation_refiner.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <thread>

#include "igmpc/core/error.h"
#include "refinement_instances.h"

namespace igmpc {
namespace {

const Objective kMinEigenvalue(Measure::kMinEigenvalue, MatrixKind::kInformation);

/// Checks bank and rate limits explicitly and everything else (area, zones on every sub-arc)
/// through the exact rollout; returns the rollout's score.
double checkedScore(const GeolocationPrediction& problem,
                    const std::vector<std::vector<double>>& controls) {
  for (int i = 0; i < problem.robotCount(); ++i) {
    const UavParameters& limits = problem.uavs()[i].model.parameters();
    double previous = problem.root().poses[i].roll;
    for (const std::vector<double>& joint : controls) {
      EXPECT_LE(std::abs(joint[i]), limits.bank_limit + 1e-12);
      EXPECT_LE(std::abs(joint[i] - previous), limits.roll_rate_limit + 1e-12);
      previous = joint[i];
    }
  }
  const auto node = problem.rollout(controls);
  EXPECT_TRUE(node.has_value());
  if (!node) return -std::numeric_limits<double>::infinity();
  EXPECT_TRUE(problem.viable(*node));
  return problem.score(*node);
}

/// One UAV at 80 m flying east, passing 60 m later a target 75 m to its left: 43 degrees from
/// nadir abeam, out of reach of its EETS options (0 and +-20 degrees, with the +-15 degree cone
/// up to 35 degrees) but not of a roll near its 30 degree bank limit.
struct ConstructedInstance {
  GeolocationPlannerConfig config;
  std::vector<UavPose> poses;
  GeolocationBelief belief;
};

ConstructedInstance constructedInstance() {
  ConstructedInstance instance;
  instance.config.uavs.push_back(testing::paperLikeUav(degreesToRadians(45.0)));
  instance.config.fixed_rolls = {0.0};
  instance.config.area.min_corner = Eigen::Vector2d(-500.0, -500.0);
  instance.config.area.max_corner = Eigen::Vector2d(500.0, 500.0);
  instance.config.safety_distance = 5.0;
  instance.config.settings.horizon = 3;
  instance.config.settings.max_doublings = 0;
  instance.config.settings.refine = true;
  UavPose pose;
  pose.x = -60.0;
  pose.altitude = 80.0;
  instance.poses = {pose};
  TargetBelief target;
  target.id = TargetId(0);
  target.estimate = Eigen::Vector3d(0.0, 75.0, 0.0);
  target.information = Eigen::Vector3d(1.0 / 64.0, 1.0 / 64.0, 1.0 / 25.0).asDiagonal();
  instance.belief = GeolocationBelief({target});
  return instance;
}

/// Options that let Ipopt cross the constructed instance's plateau: no roll sequence near the
/// seed sees the target, so the true objective stays at the prior's for about 20 iterations
/// while the soft weight's slope turns the rolls, and the default stall rule ends each solve
/// before that (DefaultStallRuleGivesUpOnTheConstructedPlateau).
IpoptRefinerOptions plateauCrossingOptions() {
  IpoptRefinerOptions options;
  options.stall_iterations = 0;
  return options;
}

GeolocationPrediction predictionOf(const ConstructedInstance& instance,
                                   const Objective& objective) {
  const GeolocationPlanner planner(instance.config);
  return GeolocationPrediction(instance.config.uavs, instance.poses, instance.belief,
                               planner.safeRegion(instance.belief), objective,
                               instance.config.step_seconds, instance.config.arc_samples);
}

/// The plan of `instance`'s planner without refinement (its EETS plan), without a deadline.
template <typename Instance>
Plan<double> eetsPlanOf(const Instance& instance, std::uint64_t seed) {
  GeolocationPlannerConfig config = instance.config;
  config.settings.refine = false;
  std::mt19937_64 random(seed);
  return GeolocationPlanner(config)
      .plan(instance.poses, instance.belief, kMinEigenvalue, random, Deadline::never())
      .plan;
}

// 45 random instances in three blocks of 15 seeds, so ctest can run the blocks side by side
// (one block takes about 40 s under the sanitizers).
class IpoptGeolocationRefinerOnRandomInstances : public ::testing::TestWithParam<int> {};

TEST_P(IpoptGeolocationRefinerOnRandomInstances,
       NeverYieldsLessThanTheSeedAndKeepsEveryHardConstraint) {
  IpoptGeolocationRefiner refiner;
  int tried = 0;
  int accepted = 0;
  constexpr std::uint64_t kBlock = 15;
  const std::uint64_t first = kBlock * static_cast<std::uint64_t>(GetParam());
  for (std::uint64_t seed = first; seed < first + kBlock; ++seed) {
    const int horizon = 3 + static_cast<int>(seed % 3);
    const testing::RefinementInstance instance =
        testing::randomRefinementInstance(2000 + seed, horizon);
    const GeolocationPlanner planner(instance.config, &refiner);
    std::mt19937_64 random(seed);
    const GeolocationPlanningResult result =
        planner.plan(instance.poses, instance.belief, kMinEigenvalue, random, Deadline::never());
    if (!result.refinement_tried) continue;
    ++tried;
    EXPECT_GE(result.plan.score, result.seed_score) << "seed " << seed;
    const GeolocationPrediction problem(instance.config.uavs, instance.poses, instance.belief,
                                        planner.safeRegion(instance.belief), kMinEigenvalue,
                                        instance.config.step_seconds, instance.config.arc_samples);
    EXPECT_DOUBLE_EQ(checkedScore(problem, result.plan.controls), result.plan.score);
    if (result.refinement_accepted) {
      ++accepted;
      // The refiner reports only strict improvements.
      EXPECT_GT(result.plan.score, result.seed_score) << "seed " << seed;
      EXPECT_EQ(result.plan.horizonSteps(), static_cast<int>(result.plan.controls.size()));
    }
  }
  std::cout << "[ measured ] seeds " << first << "-" << first + kBlock - 1 << ": refinement tried "
            << tried << ", accepted " << accepted << "\n";
  // Refinement is tried only on plans of the full horizon that end where a loiter is clear
  // (gcc Release: 10, 12 and 10 per block; clang -O1 under the sanitizers: 7 in block 1, where
  // near-ties of the EETS seed and borderline loiters fall differently): at least 6 of 15.
  EXPECT_GE(tried, 6);
  EXPECT_GT(accepted, 0);
}

INSTANTIATE_TEST_SUITE_P(SeedBlocks, IpoptGeolocationRefinerOnRandomInstances,
                         ::testing::Values(0, 1, 2));

// The stall rule ends a solve after stall_iterations iterations without a better plan or
// surrogate: a refinement that finds nothing better says it stalled and runs fewer iterations
// than the same refinement without the rule; one that finds something keeps a plan that beats
// the seed by the exact rollout. Off (the default), no solve is said to stall.
TEST(IpoptGeolocationRefiner, StallRuleEndsSolvesThatFindNothingBetter) {
  IpoptRefinerOptions stalling;
  stalling.stall_iterations = 3;
  const IpoptRefinerOptions patient = plateauCrossingOptions();
  int unimproved = 0;
  int improved = 0;
  for (std::uint64_t seed = 0; seed < 30 && (unimproved < 3 || improved < 3); ++seed) {
    const testing::RefinementInstance instance =
        testing::randomRefinementInstance(3000 + seed, 3 + static_cast<int>(seed % 3));
    const Plan<double> seed_plan = eetsPlanOf(instance, seed);
    if (seed_plan.empty()) continue;
    const GeolocationPlanner planner(instance.config);
    const GeolocationPrediction problem(instance.config.uavs, instance.poses, instance.belief,
                                        planner.safeRegion(instance.belief), kMinEigenvalue,
                                        instance.config.step_seconds, instance.config.arc_samples);
    const RefinementOutcome quick =
        IpoptGeolocationRefiner(stalling).refine(problem, seed_plan, Deadline::never());
    const RefinementOutcome slow =
        IpoptGeolocationRefiner(patient).refine(problem, seed_plan, Deadline::never());
    EXPECT_EQ(slow.solver_status.find("stalled"), std::string::npos) << slow.solver_status;
    EXPECT_LE(quick.iterations, slow.iterations) << "seed " << seed;
    if (quick.status == RefinementStatus::kNoImprovement) {
      ++unimproved;
      EXPECT_NE(quick.solver_status.find("stalled"), std::string::npos) << quick.solver_status;
      EXPECT_LT(quick.iterations, slow.iterations) << "seed " << seed;
    } else if (quick.status == RefinementStatus::kImproved) {
      ++improved;
      ASSERT_TRUE(quick.controls.has_value());
      EXPECT_GT(checkedScore(problem, *quick.controls), seed_plan.score) << "seed " << seed;
    }
  }
  EXPECT_GE(unimproved, 3);
  EXPECT_GE(improved, 1);
}

TEST(IpoptGeolocationRefiner, ContinuousRollSeesATargetTheDiscreteOptionsMiss) {
  const ConstructedInstance instance = constructedInstance();
  IpoptGeolocationRefiner refiner(plateauCrossingOptions());
  const GeolocationPlanner planner(instance.config, &refiner);
  std::mt19937_64 random(1);
  const GeolocationPlanningResult result =
      planner.plan(instance.poses, instance.belief, kMinEigenvalue, random, Deadline::never());
  ASSERT_TRUE(result.refinement_tried);
  ASSERT_TRUE(result.refinement_accepted) << result.refinement_status;
  const GeolocationPrediction problem = predictionOf(instance, kMinEigenvalue);
  // The EETS sees nothing: its score is the prior's smallest eigenvalue (1/64).
  EXPECT_NEAR(result.seed_score, 1.0 / 64.0, 1e-12);
  const double refined = checkedScore(problem, result.plan.controls);
  EXPECT_DOUBLE_EQ(refined, result.plan.score);
  EXPECT_GT(refined, 1.3 * result.seed_score);
  // ... by rolling further than any option.
  double largest = 0.0;
  for (const std::vector<double>& joint : result.plan.controls) {
    largest = std::max(largest, std::abs(joint[0]));
  }
  EXPECT_GT(largest, degreesToRadians(20.0) + 1e-3);
}

// What the default stall rule costs, stated so that a change of the rule shows here and in
// docs/refinement.md ("Speed"): on the constructed plateau it finds nothing better, in fewer
// iterations than the refinement without it needs to find the view
// (ContinuousRollSeesATargetTheDiscreteOptionsMiss).
TEST(IpoptGeolocationRefiner, DefaultStallRuleGivesUpOnTheConstructedPlateau) {
  const ConstructedInstance instance = constructedInstance();
  const GeolocationPrediction problem = predictionOf(instance, kMinEigenvalue);
  const Plan<double> seed = eetsPlanOf(instance, 1);
  const RefinementOutcome outcome =
      IpoptGeolocationRefiner().refine(problem, seed, Deadline::never());
  EXPECT_EQ(outcome.status, RefinementStatus::kNoImprovement) << outcome.solver_status;
  const RefinementOutcome crossing =
      IpoptGeolocationRefiner(plateauCrossingOptions()).refine(problem, seed, Deadline::never());
  EXPECT_EQ(crossing.status, RefinementStatus::kImproved) << crossing.solver_status;
  EXPECT_LT(outcome.iterations, crossing.iterations);
}

TEST(IpoptGeolocationRefiner, FieldOfViewMarginRanksPlansByTheNarrowedCone) {
  // With a 2 degree margin the refiner must still beat the seed's exact objective and must see
  // the target inside the narrowed cone too (without a margin the refined plan here only grazes
  // the cone's edge, and its narrowed-cone objective stays at the prior's).
  const ConstructedInstance instance = constructedInstance();
  const GeolocationPrediction problem = predictionOf(instance, kMinEigenvalue);
  IpoptRefinerOptions options = plateauCrossingOptions();
  options.nlp.field_of_view_margin = degreesToRadians(2.0);
  IpoptGeolocationRefiner refiner(options);
  Plan<double> seed;
  seed.controls.assign(3, std::vector<double>{0.0});
  const RefinementOutcome outcome = refiner.refine(problem, seed, Deadline::never());
  ASSERT_TRUE(outcome.controls.has_value()) << outcome.solver_status;
  EXPECT_GT(checkedScore(problem, *outcome.controls), checkedScore(problem, seed.controls));

  ConstructedInstance narrowed_instance = instance;
  CameraParameters camera = narrowed_instance.config.uavs[0].camera.parameters();
  camera.half_field_of_view -= options.nlp.field_of_view_margin;
  narrowed_instance.config.uavs[0].camera = BearingElevationCamera(camera);
  const GeolocationPrediction narrowed = predictionOf(narrowed_instance, kMinEigenvalue);
  EXPECT_GT(narrowed.score(*narrowed.rollout(*outcome.controls)),
            narrowed.score(*narrowed.rollout(seed.controls)));
}

TEST(IpoptGeolocationRefiner, UnsupportedObjectiveReturnsNoControls) {
  const ConstructedInstance instance = constructedInstance();
  IpoptGeolocationRefiner refiner;
  Plan<double> seed;
  seed.controls.assign(3, std::vector<double>{0.0});
  for (const Objective& objective : {Objective(Measure::kTrace, MatrixKind::kInformation),
                                     Objective(Measure::kLogDeterminant, MatrixKind::kInformation),
                                     Objective(Measure::kMinEigenvalue, MatrixKind::kCovariance)}) {
    const GeolocationPrediction problem = predictionOf(instance, objective);
    const RefinementOutcome outcome = refiner.refine(problem, seed, Deadline::never());
    EXPECT_FALSE(outcome.controls.has_value()) << objective.name();
    EXPECT_EQ(outcome.solver_status, "unsupported objective");
    EXPECT_EQ(outcome.status, RefinementStatus::kUnsupported);
    EXPECT_EQ(outcome.iterations, 0);
  }
}

TEST(IpoptGeolocationRefiner, PassedDeadlineReturnsNoControls) {
  const ConstructedInstance instance = constructedInstance();
  const GeolocationPrediction problem = predictionOf(instance, kMinEigenvalue);
  Plan<double> seed;
  seed.controls.assign(3, std::vector<double>{0.0});
  IpoptGeolocationRefiner refiner;
  Deadline passed;
  passed.at = Clock::now() - std::chrono::seconds(1);
  const RefinementOutcome outcome = refiner.refine(problem, seed, passed);
  EXPECT_FALSE(outcome.controls.has_value());
  EXPECT_EQ(outcome.status, RefinementStatus::kDeadline);
  EXPECT_EQ(outcome.iterations, 0);
  EXPECT_EQ(outcome.evaluations, 0);
  EXPECT_NE(outcome.solver_status.find("deadline passed"), std::string::npos);
}

TEST(IpoptGeolocationRefiner, TinyDeadlineKeepsTheSeedPlanAndSaysSo) {
  // 0.1 ms: less than one Ipopt solve needs to start; the seed is the EETS plan.
  const ConstructedInstance instance = constructedInstance();
  const Plan<double> eets = eetsPlanOf(instance, 1);
  ASSERT_EQ(eets.status, PlannerStatus::kExactSolution);
  IpoptGeolocationRefiner refiner(plateauCrossingOptions());
  const RefinementOutcome outcome =
      refiner.refine(predictionOf(instance, kMinEigenvalue), eets, Deadline::in(1e-4));
  EXPECT_EQ(outcome.status, RefinementStatus::kDeadline) << outcome.solver_status;
  EXPECT_FALSE(outcome.controls.has_value());  // the caller keeps the seed
  EXPECT_EQ(outcome.evaluations, 0);
  // Without a deadline the same seed is refined.
  EXPECT_EQ(refiner.refine(predictionOf(instance, kMinEigenvalue), eets, Deadline::never()).status,
            RefinementStatus::kImproved);
}

TEST(IpoptGeolocationRefiner, DeadlineInMidSolveKeepsTheBestPlanFoundBeforeIt) {
  // Deadlines at fractions of a whole refinement's time, so that most pass in mid-solve: at most
  // one evaluation call begins after the deadline (the one that ends the solve; the refiner
  // often stops before it, where Ipopt's next stretch of work would end late), and controls
  // returned are a strictly better plan found before it (RefinementTnlp's tests put the
  // deadline at an exact call).
  const testing::RefinementInstance instance = testing::randomRefinementInstance(2003, 5);
  const GeolocationPlanner planner(instance.config);
  const GeolocationPrediction problem(instance.config.uavs, instance.poses, instance.belief,
                                      planner.safeRegion(instance.belief), kMinEigenvalue,
                                      instance.config.step_seconds, instance.config.arc_samples);
  const Plan<double> seed = eetsPlanOf(instance, 3);
  IpoptGeolocationRefiner refiner;
  const Clock::time_point start = Clock::now();
  const RefinementOutcome whole = refiner.refine(problem, seed, Deadline::never());
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  ASSERT_GT(whole.evaluations, 20) << whole.solver_status;
  int ended_mid_solve = 0;
  for (double fraction : {0.2, 0.4, 0.6, 0.8}) {
    const RefinementOutcome outcome =
        refiner.refine(problem, seed, Deadline::in(fraction * seconds));
    EXPECT_LE(outcome.late_evaluations, 1) << fraction << ": " << outcome.solver_status;
    if (outcome.status == RefinementStatus::kDeadline && outcome.evaluations > 0) ++ended_mid_solve;
    if (outcome.controls) {
      EXPECT_GT(checkedScore(problem, *outcome.controls), checkedScore(problem, seed.controls));
    }
  }
  EXPECT_GT(ended_mid_solve, 0);
}

TEST(IpoptGeolocationRefiner, SkipsWithoutASolveWhenTheTargetIsOutOfReach) {
  // The constructed target, whose view the refinement wins, moved out of reach (2 km away), or
  // 100 m abeam, hidden inside a zone wider than the camera's footprint at the bank limit (80 tan
  // 45 deg = 80 m): no plan can beat the seed, so no solve runs.
  IpoptGeolocationRefiner refiner(plateauCrossingOptions());
  Plan<double> seed;
  seed.controls.assign(3, std::vector<double>{0.0});
  ConstructedInstance far = constructedInstance();
  TargetBelief target = far.belief.targets()[0];
  target.estimate = Eigen::Vector3d(0.0, 2000.0, 0.0);
  far.belief = GeolocationBelief({target});
  ConstructedInstance hidden = constructedInstance();
  hidden.config.safety_distance = 65.0;  // zone radius 2.45 * 8 + 65 = 84.6 m
  target = hidden.belief.targets()[0];
  target.estimate = Eigen::Vector3d(0.0, 100.0, 0.0);  // the level seed passes 100 m off
  hidden.belief = GeolocationBelief({target});
  for (const ConstructedInstance* instance : {&far, &hidden}) {
    const RefinementOutcome outcome =
        refiner.refine(predictionOf(*instance, kMinEigenvalue), seed, Deadline::never());
    EXPECT_EQ(outcome.status, RefinementStatus::kSkipped) << outcome.solver_status;
    EXPECT_FALSE(outcome.controls.has_value());
    EXPECT_EQ(outcome.evaluations, 0);
  }
  // In reach and in view of a steep roll: refined
  // (ContinuousRollSeesATargetTheDiscreteOptionsMiss).
  const RefinementOutcome outcome =
      refiner.refine(predictionOf(constructedInstance(), kMinEigenvalue), seed, Deadline::never());
  EXPECT_EQ(outcome.status, RefinementStatus::kImproved) << outcome.solver_status;
}

TEST(IpoptGeolocationRefiner, IgnoresAnIpoptOptFileAndPrintsNothing) {
  // An ipopt.opt in the working directory that would stop Ipopt at once and make it verbose.
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() / ("igmpc_refine_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(directory);
  std::ofstream(directory / "ipopt.opt") << "max_iter 0\nprint_level 5\nsb no\n";
  const std::filesystem::path previous = std::filesystem::current_path();
  std::filesystem::current_path(directory);

  const ConstructedInstance instance = constructedInstance();
  const GeolocationPrediction problem = predictionOf(instance, kMinEigenvalue);
  Plan<double> seed;
  seed.controls.assign(3, std::vector<double>{0.0});
  IpoptGeolocationRefiner refiner;
  ::testing::internal::CaptureStdout();
  const RefinementOutcome outcome = refiner.refine(problem, seed, Deadline::never());
  const std::string printed = ::testing::internal::GetCapturedStdout();

  std::filesystem::current_path(previous);
  std::filesystem::remove_all(directory);
  EXPECT_GT(outcome.iterations, 0);
  EXPECT_EQ(printed, "");
}

TEST(IpoptGeolocationRefiner, ConcurrentRefinementsAreSerialisedAndAgree) {
  // Ipopt 3.11 crashes when two solves run at once; the refiner's mutex must prevent that, and
  // each thread must get the answer a lone call gives (Ipopt is deterministic).
  const ConstructedInstance instance = constructedInstance();
  const GeolocationPrediction problem = predictionOf(instance, kMinEigenvalue);
  Plan<double> seed;
  seed.controls.assign(3, std::vector<double>{0.0});
  IpoptGeolocationRefiner alone(plateauCrossingOptions());
  const RefinementOutcome expected = alone.refine(problem, seed, Deadline::never());
  ASSERT_TRUE(expected.controls.has_value());
  std::vector<RefinementOutcome> outcomes(4);
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < outcomes.size(); ++k) {
    threads.emplace_back([&, k] {
      IpoptGeolocationRefiner refiner(plateauCrossingOptions());
      outcomes[k] = refiner.refine(problem, seed, Deadline::never());
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (const RefinementOutcome& outcome : outcomes) {
    ASSERT_TRUE(outcome.controls.has_value());
    EXPECT_EQ(*outcome.controls, *expected.controls);
    EXPECT_EQ(outcome.iterations, expected.iterations);
  }
}

TEST(IpoptGeolocationRefiner, InvalidOptionsNameTheField) {
  IpoptRefinerOptions options;
  EXPECT_TRUE(options.validate().empty());
  options.max_iterations = 0;
  EXPECT_NE(options.validate().find("max_iterations"), std::string::npos);
  options = {};
  options.nlp.field_of_view_softness = -1.0;
  EXPECT_NE(options.validate().find("nlp.field_of_view_softness"), std::string::npos);
  options = {};
  options.continuation_softness = {0.01, 2.0};
  EXPECT_NE(options.validate().find("continuation_softness[1]"), std::string::npos);
  options = {};
  options.barrier_strategy = "probing";
  EXPECT_NE(options.validate().find("barrier_strategy"), std::string::npos);
  options = {};
  options.stall_iterations = -1;
  EXPECT_NE(options.validate().find("stall_iterations"), std::string::npos);
  options = {};
  options.max_seconds = 0.0;
  try {
    IpoptGeolocationRefiner refiner(options);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& error) {
    EXPECT_NE(std::string(error.what()).find("max_seconds"), std::string::npos);
  }
}

}  // namespace
}  // namespace igmpc
