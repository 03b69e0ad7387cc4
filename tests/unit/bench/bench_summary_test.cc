// SPDX-License-Identifier: Apache-2.0
// The bench summary on small hand-made runs: which plans count as exact planners disagreeing,
// and how late the planners answered under a deadline.
#include "igmpc/bench/bench_summary.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

namespace igmpc::bench {
namespace {

StepSample sampleOf(int step, double score, PlannerStatus status = PlannerStatus::kExactSolution) {
  StepSample sample;
  sample.step = step;
  sample.score = score;
  sample.status = status;
  return sample;
}

VariantRun runOfVariant(Variant variant, std::vector<StepSample> samples) {
  VariantRun run;
  run.variant = variant;
  run.samples = std::move(samples);
  return run;
}

Measurement measurementOf(std::vector<VariantRun> runs) {
  Measurement measurement;
  measurement.workload = {"geolocation", 2, 3, 3, 729.0};
  measurement.runs = std::move(runs);
  return measurement;
}

DeadlineRun deadlineRunOf(const std::vector<double>& late_milliseconds, bool deadline_bound) {
  DeadlineRun run;
  for (std::size_t k = 0; k < late_milliseconds.size(); ++k) {
    DeadlineSample sample;
    sample.step = static_cast<int>(k);
    sample.late_milliseconds = late_milliseconds[k];
    sample.deadline_bound = deadline_bound;
    run.samples.push_back(sample);
  }
  return run;
}

TEST(BenchSummary, ExactMismatchesAreZeroWhenEveryExactPlannerAgrees) {
  BenchRun run;
  run.grid.push_back(measurementOf(
      {runOfVariant(Variant::kNaiveRollouts, {sampleOf(0, 1.5)}),
       runOfVariant(Variant::kExhaustiveTree, {sampleOf(0, 1.5), sampleOf(1, 2.25)}),
       runOfVariant(Variant::kBranchAndBound, {sampleOf(0, 1.5), sampleOf(1, 2.25)}),
       runOfVariant(Variant::kBranchAndBoundTwoThreads, {sampleOf(0, 1.5), sampleOf(1, 2.25)})}));
  EXPECT_EQ(exactMismatches(run), 0);
}

TEST(BenchSummary, ExactMismatchesCountEveryStepAnExactPlannerDiffersFromBranchAndBound) {
  BenchRun run;
  run.grid.push_back(measurementOf(
      {runOfVariant(Variant::kBranchAndBound, {sampleOf(0, 1.5), sampleOf(1, 2.25)}),
       // The last digit differs at step 1.
       runOfVariant(Variant::kExhaustiveTree,
                    {sampleOf(0, 1.5), sampleOf(1, std::nextafter(2.25, 3.0))}),
       // The same objective under another status.
       runOfVariant(Variant::kNaiveRollouts, {sampleOf(0, 1.5, PlannerStatus::kTimeout)})}));
  EXPECT_EQ(exactMismatches(run), 2);
}

TEST(BenchSummary, ExactMismatchesLeaveOutCoordinateDescent) {
  BenchRun run;
  run.grid.push_back(
      measurementOf({runOfVariant(Variant::kBranchAndBound, {sampleOf(0, 1.5)}),
                     runOfVariant(Variant::kCoordinateDescent,
                                  {sampleOf(0, 1.0, PlannerStatus::kApproximateSolution)})}));
  EXPECT_EQ(exactMismatches(run), 0);
}

TEST(BenchSummary, ExactMismatchesCompareOnlyTheStatusOfInfeasibleSteps) {
  BenchRun run;
  run.grid.push_back(measurementOf(
      {runOfVariant(Variant::kBranchAndBound, {sampleOf(0, 0.5, PlannerStatus::kInfeasible)}),
       runOfVariant(Variant::kNaiveRollouts, {sampleOf(0, -1.0, PlannerStatus::kInfeasible)})}));
  EXPECT_EQ(exactMismatches(run), 0);
}

TEST(BenchSummary, ExactMismatchesSkipStepsTheReferenceDidNotPlan) {
  BenchRun run;
  run.grid.push_back(measurementOf(
      {runOfVariant(Variant::kBranchAndBound, {sampleOf(1, 2.0)}),
       runOfVariant(Variant::kExhaustiveTree, {sampleOf(0, 7.0), sampleOf(1, 2.0)})}));
  EXPECT_EQ(exactMismatches(run), 0);
}

TEST(BenchSummary, ExactMismatchesCheckSplamAgainstThePlainTreeAndAddTheGrid) {
  BenchRun run;
  run.grid.push_back(measurementOf({runOfVariant(Variant::kBranchAndBound, {sampleOf(0, 1.0)}),
                                    runOfVariant(Variant::kExhaustiveTree, {sampleOf(0, 1.25)})}));
  run.splam = measurementOf(
      {runOfVariant(Variant::kExhaustiveTree, {sampleOf(0, 4.0), sampleOf(1, 5.0)}),
       runOfVariant(Variant::kExhaustiveTreeTwoThreads, {sampleOf(0, 4.0), sampleOf(1, 5.5)})});
  run.splam.workload.section = "splam";
  EXPECT_EQ(exactMismatches(run), 2);
}

TEST(BenchSummary, MaxDeadlineLatenessIsNanWhenNothingWasMeasured) {
  BenchRun run;
  EXPECT_TRUE(std::isnan(maxDeadlineLateness(run)));
  run.deadlines.push_back(deadlineRunOf({}, true));
  EXPECT_TRUE(std::isnan(maxDeadlineLateness(run)));
}

TEST(BenchSummary, MaxDeadlineLatenessIsTheLatestCallOverEveryRun) {
  BenchRun run;
  run.deadlines.push_back(deadlineRunOf({-3.0, 7.5}, true));
  run.deadlines.push_back(deadlineRunOf({2.0, 12.25, -1.0}, true));
  run.deadlines.push_back(deadlineRunOf({4.0}, true));
  EXPECT_EQ(maxDeadlineLateness(run), 12.25);
}

TEST(BenchSummary, MaxDeadlineLatenessIsNegativeWhenEveryCallWasEarly) {
  BenchRun run;
  run.deadlines.push_back(deadlineRunOf({-4.0, -2.5, -30.0}, false));
  EXPECT_EQ(maxDeadlineLateness(run), -2.5);
}

TEST(BenchSummary, MaxDeadlineLatenessCountsCallsTheDeadlineDidNotEnd) {
  BenchRun run;
  run.deadlines.push_back(deadlineRunOf({5.0}, true));
  run.deadlines.push_back(deadlineRunOf({20.0}, false));
  EXPECT_EQ(maxDeadlineLateness(run), 20.0);
}

}  // namespace
}  // namespace igmpc::bench
