// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <random>

#include "igmpc/planning/exhaustive_tree_search.h"
#include "igmpc/planning/geolocation_prediction.h"
#include "igmpc/planning/splam_prediction.h"
#include "planning_test_instances.h"
#include "search_instances.h"

namespace igmpc {
namespace {

using testing::expectSamePlan;
using testing::measureNumber;
using testing::searchOptions;

TEST(ParallelTreeSearch, TwoThreadsReturnTheSamePlanAsOne) {
  std::mt19937_64 random(404);
  for (int instance = 0; instance < 60; ++instance) {
    SCOPED_TRACE(instance);
    const int uavs = 1 + instance % 3;
    const int decisions = uavs == 3 ? 2 : 2 + instance % 3;
    const Measure measure = measureNumber(instance);
    const auto problem = instance % 2 == 0
                             ? testing::randomGeolocationInstance(random, uavs, 3, measure)
                             : testing::spreadGeolocationInstance(random, uavs, 3, measure);
    for (bool branch_and_bound : {false, true}) {
      const auto one = ExhaustiveTreeSearch<GeolocationPrediction>(
                           searchOptions(decisions, 1, branch_and_bound, true, 1))
                           .solve(problem, Deadline::never());
      const auto two = ExhaustiveTreeSearch<GeolocationPrediction>(
                           searchOptions(decisions, 1, branch_and_bound, true, 2))
                           .solve(problem, Deadline::never());
      expectSamePlan(one, two);
    }
  }
}

TEST(ParallelTreeSearch, PlainTreeExpandsTheSameNodesOnAnyThreadCount) {
  std::mt19937_64 random(9);
  for (int instance = 0; instance < 12; ++instance) {
    SCOPED_TRACE(instance);
    const auto problem = testing::randomGeolocationInstance(random, 2, 3);
    for (bool tables : {false, true}) {
      const auto one =
          ExhaustiveTreeSearch<GeolocationPrediction>(searchOptions(3, 0, false, tables, 1))
              .solve(problem, Deadline::never());
      for (int threads : {2, 3, 7}) {
        const auto many =
            ExhaustiveTreeSearch<GeolocationPrediction>(searchOptions(3, 0, false, tables, threads))
                .solve(problem, Deadline::never());
        expectSamePlan(one, many);
        EXPECT_EQ(one.nodes_expanded, many.nodes_expanded) << threads << " threads";
      }
    }
  }
}

TEST(ParallelTreeSearch, SplamTwoThreadsReturnTheSamePlanAsOne) {
  std::mt19937_64 random(21);
  const EkfSlam filter = testing::splamFilter(5.0);
  for (int instance = 0; instance < 20; ++instance) {
    SCOPED_TRACE(instance);
    const SlamBelief belief = testing::randomSlamBelief(random, 2 + instance % 4);
    const SplamPrediction problem(filter, belief, testing::splamOptions(),
                                  testing::splamSafeRegion(belief, 0.2),
                                  Objective(Measure::kTracePerRow, MatrixKind::kCovariance), 0.4);
    const auto one = ExhaustiveTreeSearch<SplamPrediction>(searchOptions(4, 1, true, true, 1))
                         .solve(problem, Deadline::never());
    const auto two = ExhaustiveTreeSearch<SplamPrediction>(searchOptions(4, 1, true, true, 2))
                         .solve(problem, Deadline::never());
    expectSamePlan(one, two);
    EXPECT_EQ(one.nodes_expanded, two.nodes_expanded);
  }
}

TEST(ParallelTreeSearch, MoreThreadsThanSubtreesStillAgree) {
  std::mt19937_64 random(2);
  const auto problem = testing::randomGeolocationInstance(random, 1, 2);
  const auto one = ExhaustiveTreeSearch<GeolocationPrediction>(searchOptions(1, 0, true, true, 1))
                       .solve(problem, Deadline::never());
  const auto many = ExhaustiveTreeSearch<GeolocationPrediction>(searchOptions(1, 0, true, true, 16))
                        .solve(problem, Deadline::never());
  expectSamePlan(one, many);
}

TEST(ParallelTreeSearch, InfeasibleSearchesAgreeOnTheBestPrefix) {
  std::mt19937_64 random(13);
  for (int instance = 0; instance < 8; ++instance) {
    SCOPED_TRACE(instance);
    const auto problem = testing::boxedInInstance(random, 2, measureNumber(instance));
    const auto one = ExhaustiveTreeSearch<GeolocationPrediction>(searchOptions(5, 0, true, true, 1))
                         .solve(problem, Deadline::never());
    const auto two = ExhaustiveTreeSearch<GeolocationPrediction>(searchOptions(5, 0, true, true, 2))
                         .solve(problem, Deadline::never());
    EXPECT_EQ(one.status, PlannerStatus::kInfeasible);
    expectSamePlan(one, two);
  }
}

TEST(ParallelTreeSearch, ThreadCountIsValidated) {
  TreeSearchOptions options;
  options.threads = 0;
  EXPECT_THROW(ExhaustiveTreeSearch<GeolocationPrediction>{options}, InvalidArgument);
}

}  // namespace
}  // namespace igmpc
