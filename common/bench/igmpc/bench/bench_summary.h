// SPDX-License-Identifier: Apache-2.0
#pragma once

// What a bench run shows: whether the exact planners agree, how late the planners answered,
// the targets of docs/performance.md and the tables of bench.md and report.html, computed from
// a BenchRun without writing anything (bench_report.h writes the files). Also the lookups and
// number formats the tables, the CSV files and the figures share.

#include <cmath>
#include <string>
#include <vector>

#include "igmpc/bench/bench_run.h"
#include "igmpc/report/report_content.h"

namespace igmpc::bench {

/// The planners in the order of the grid's columns and the figures' series.
constexpr Variant kVariants[] = {Variant::kNaiveRollouts,
                                 Variant::kExhaustiveTree,
                                 Variant::kExhaustiveTreeTwoThreads,
                                 Variant::kBranchAndBound,
                                 Variant::kBranchAndBoundTwoThreads,
                                 Variant::kCoordinateDescent};

/// How late a planner may answer [ms] (docs/performance.md, "Deadlines").
constexpr double kDeadlineTolerance = 10.0;

/// Plans of exact variants that differ from branch and bound's (or the plain tree's) at the same
/// step: objective or status. Zero when the exact planners agree, as they must.
int exactMismatches(const BenchRun& run);

/// How far past its deadline a planner answered, at most, over every call of the deadline
/// measurement [ms] (negative: all early; NaN: none measured).
double maxDeadlineLateness(const BenchRun& run);

/// One target of docs/performance.md against this run.
struct BenchTarget {
  std::string name;
  std::string measured;
  std::string met;  ///< "yes", "no" or "not measured".
};

/// Every target, measured or not, in the order of the target table.
std::vector<BenchTarget> benchTargets(const BenchRun& run);

/// The tables of bench.md and report.html, in order: the targets, the grid, then SPLAM, the
/// anytime planner, its profile and the deadlines when they were measured.
std::vector<ReportTable> benchTables(const BenchRun& run);

/// The anytime planner's short-deadline plans against its long-deadline plans.
struct AnytimeSummary {
  double max_late_ms = 0.0;  ///< Largest time past the short deadline.
  double min_ratio = std::nan("");
  double median_ratio = std::nan("");
  /// Per step, the short plan's log det gain over the root divided by the long plan's.
  double min_gain_ratio = std::nan("");
  double median_gain_ratio = std::nan("");
};

AnytimeSummary anytimeSummary(const BenchRun& run);

/// The run of `variant` in `measurement`, or null if it did not run there.
const VariantRun* runOf(const Measurement& measurement, Variant variant);

/// `field` of every sample of `run` (none when `run` is null).
std::vector<double> sampleValues(const VariantRun* run, double (*field)(const StepSample&));
double millisecondsOf(const StepSample& sample);
double nodesOf(const StepSample& sample);
/// Median of `field` over the samples of `run` (NaN when null or empty).
double medianOf(const VariantRun* run, double (*field)(const StepSample&));

/// Steps at which `run`, if exact, differs from the reference run (branch and bound, else the
/// plain tree) of `measurement` in status or, when feasible, objective.
int mismatchesOf(const Measurement& measurement, const VariantRun& run);

/// Per step, coordinate descent's objective over the exact one (where the exact one is > 0).
std::vector<double> descentRatios(const Measurement& measurement);

/// "exact" or "CD", and " + Ipopt" when refined.
std::string deadlineCaseName(const DeadlineCase& configuration);

/// How late each call of `run` answered [ms]; with `bound_only`, only the calls the deadline
/// ended.
std::vector<double> latenessOf(const DeadlineRun& run, bool bound_only);

/// `value` with `decimals` decimals ("-" when not finite).
std::string fixedText(double value, int decimals);
/// Every digit of a double, so files can be compared for exact equality.
std::string exactText(double value);

}  // namespace igmpc::bench
