// SPDX-License-Identifier: Apache-2.0
#include "igmpc/bench/bench_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace igmpc::bench {
namespace {

/// The exact run the others are checked against: branch and bound, else the plain tree.
const VariantRun* referenceOf(const Measurement& measurement) {
  if (const VariantRun* run = runOf(measurement, Variant::kBranchAndBound)) return run;
  return runOf(measurement, Variant::kExhaustiveTree);
}

const StepSample* sampleAt(const VariantRun& run, int step) {
  for (const StepSample& sample : run.samples) {
    if (sample.step == step) return &sample;
  }
  return nullptr;
}

/// Median over the steps both ran of base / other (per-step ratios, as the machine's load
/// drifts slower than one step).
double medianSpeedUp(const VariantRun* base, const VariantRun* other) {
  if (base == nullptr || other == nullptr) return std::nan("");
  std::vector<double> ratios;
  for (const StepSample& sample : other->samples) {
    const StepSample* baseline = sampleAt(*base, sample.step);
    if (baseline != nullptr && sample.milliseconds > 0.0) {
      ratios.push_back(baseline->milliseconds / sample.milliseconds);
    }
  }
  return median(ratios);
}

bool sameOutcome(const StepSample& a, const StepSample& b) {
  if (a.status != b.status) return false;
  // The naive baseline keeps no prefix of an infeasible horizon; only the status is compared.
  return a.status == PlannerStatus::kInfeasible || a.score == b.score;
}

const Measurement* cellOf(const BenchRun& run, int robots, int horizon, int targets) {
  for (const Measurement& measurement : run.grid) {
    const Workload& w = measurement.workload;
    if (w.robots == robots && w.horizon == horizon && w.targets == targets) return &measurement;
  }
  return nullptr;
}

ReportTable gridTable(const BenchRun& run) {
  ReportTable table;
  table.caption =
      "Geolocation: median planning time per step [ms] and median nodes expanded, against robots "
      "n, horizon N and targets m (Nw = 3)";
  table.header = {"n",
                  "N",
                  "m",
                  "sequences",
                  "naive ms",
                  "tree ms",
                  "tree 2 threads ms",
                  "B&B ms",
                  "B&B 2 threads ms",
                  "CD ms",
                  "naive nodes",
                  "tree nodes",
                  "B&B nodes",
                  "CD nodes",
                  "CD / exact objective (median, min)",
                  "exact plans differing"};
  for (const Measurement& measurement : run.grid) {
    const Workload& w = measurement.workload;
    std::vector<std::string> row = {std::to_string(w.robots), std::to_string(w.horizon),
                                    std::to_string(w.targets), fixedText(w.sequences, 0)};
    for (Variant variant : kVariants) {
      row.push_back(fixedText(medianOf(runOf(measurement, variant), millisecondsOf), 3));
    }
    for (Variant variant : {Variant::kNaiveRollouts, Variant::kExhaustiveTree,
                            Variant::kBranchAndBound, Variant::kCoordinateDescent}) {
      row.push_back(fixedText(medianOf(runOf(measurement, variant), nodesOf), 0));
    }
    const std::vector<double> ratios = descentRatios(measurement);
    row.push_back(ratios.empty()
                      ? "-"
                      : fixedText(median(ratios), 4) + ", " + fixedText(quantile(ratios, 0.0), 4));
    int mismatches = 0;
    for (const VariantRun& variant_run : measurement.runs) {
      mismatches += mismatchesOf(measurement, variant_run);
    }
    row.push_back(std::to_string(mismatches));
    table.rows.push_back(std::move(row));
  }
  return table;
}

ReportTable variantTable(const Measurement& measurement, const std::string& caption) {
  ReportTable table;
  table.caption = caption;
  table.header = {"planner", "steps",        "median ms",      "p90 ms",
                  "max ms",  "median nodes", "plans differing"};
  for (const VariantRun& run : measurement.runs) {
    const std::vector<double> times = sampleValues(&run, millisecondsOf);
    table.rows.push_back({variantName(run.variant), std::to_string(run.samples.size()),
                          fixedText(median(times), 3), fixedText(quantile(times, 0.9), 3),
                          fixedText(quantile(times, 1.0), 3), fixedText(medianOf(&run, nodesOf), 0),
                          std::to_string(mismatchesOf(measurement, run))});
  }
  return table;
}

ReportTable anytimeTable(const BenchRun& run) {
  ReportTable table;
  table.caption = "Anytime coordinate descent, n = " + std::to_string(run.anytime_robots) +
                  ", m = " + std::to_string(run.anytime_targets) +
                  ", N = " + std::to_string(run.anytime_horizon) +
                  ", Nw = 3: the same problem at every step under a short and a long deadline";
  table.header = {
      "deadline s",           "steps",         "median ms",       "max ms",
      "max past deadline ms", "median rounds", "converged steps", "median objective (min eig)",
      "median log det gain"};
  for (int which = 0; which < 2; ++which) {
    const double deadline = which == 0 ? run.short_deadline : run.long_deadline;
    std::vector<double> times, rounds, objectives, gains;
    int converged = 0;
    double late = 0.0;
    for (const AnytimeStep& step : run.anytime) {
      const CoordinateDescentResult& result = which == 0 ? step.short_result : step.long_result;
      gains.push_back((which == 0 ? step.short_log_det : step.long_log_det) - step.root_log_det);
      const double milliseconds = which == 0 ? step.short_milliseconds : step.long_milliseconds;
      times.push_back(milliseconds);
      rounds.push_back(result.rounds);
      objectives.push_back(result.objective);
      converged += result.status == CoordinateDescentStatus::kConverged ? 1 : 0;
      late = std::max(late, milliseconds - 1e3 * deadline);
    }
    table.rows.push_back({fixedText(deadline, 2), std::to_string(run.anytime.size()),
                          fixedText(median(times), 3), fixedText(quantile(times, 1.0), 3),
                          fixedText(std::max(late, 0.0), 3), fixedText(median(rounds), 1),
                          std::to_string(converged), exactText(median(objectives)),
                          fixedText(median(gains), 4)});
  }
  return table;
}

std::string verdict(bool measured, bool met) {
  return !measured ? "not measured" : (met ? "yes" : "no");
}

ReportTable targetTable(const BenchRun& run) {
  ReportTable table;
  table.caption = "Targets (this run)";
  table.header = {"target", "measured", "met"};
  for (const BenchTarget& target : benchTargets(run)) {
    table.rows.push_back({target.name, target.measured, target.met});
  }
  return table;
}

ReportTable anytimeProfileTable(const BenchRun& run) {
  ReportTable table;
  table.caption = "Anytime coordinate descent on the first step under each deadline";
  table.header = {"deadline s", "ms", "status", "rounds", "min eig", "log det gain"};
  for (const AnytimePoint& point : run.anytime_profile) {
    char deadline[32];
    std::snprintf(deadline, sizeof(deadline), "%g", point.deadline);
    table.rows.push_back({deadline, fixedText(point.milliseconds, 3),
                          coordinateDescentStatusName(point.result.status),
                          std::to_string(point.result.rounds), exactText(point.result.objective),
                          fixedText(point.log_det_gain, 4)});
  }
  return table;
}

ReportTable deadlineTable(const BenchRun& run) {
  ReportTable table;
  table.caption =
      "Planning under a deadline: wall time of each planning call minus its deadline "
      "[ms], negative when early; \"bound\": steps whose search timed out or whose refinement "
      "was cut short by the deadline";
  table.header = {"n",
                  "m",
                  "planner",
                  "deadline s",
                  "steps",
                  "bound",
                  "refined: accepted / skipped",
                  "median ms late",
                  "p90 ms late",
                  "max ms late",
                  "calls > 10 ms late"};
  for (const DeadlineRun& deadline_run : run.deadlines) {
    const DeadlineCase& c = deadline_run.configuration;
    int bound = 0, accepted = 0, skipped = 0, tried = 0, over = 0;
    for (const DeadlineSample& sample : deadline_run.samples) {
      bound += sample.deadline_bound ? 1 : 0;
      tried += sample.refinement ? 1 : 0;
      accepted += sample.refinement_accepted ? 1 : 0;
      skipped += sample.refinement == RefinementStatus::kSkipped ? 1 : 0;
      over += sample.late_milliseconds > kDeadlineTolerance ? 1 : 0;
    }
    const std::vector<double> late = latenessOf(deadline_run, false);
    char deadline[32];
    std::snprintf(deadline, sizeof(deadline), "%g", c.deadline);
    table.rows.push_back({std::to_string(c.robots), std::to_string(c.targets), deadlineCaseName(c),
                          deadline, std::to_string(deadline_run.samples.size()),
                          std::to_string(bound),
                          c.refine ? std::to_string(tried) + ": " + std::to_string(accepted) +
                                         " / " + std::to_string(skipped)
                                   : "-",
                          fixedText(median(late), 3), fixedText(quantile(late, 0.9), 3),
                          fixedText(quantile(late, 1.0), 3), std::to_string(over)});
  }
  return table;
}

}  // namespace

std::string fixedText(double value, int decimals) {
  if (!std::isfinite(value)) return "-";
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

std::string exactText(double value) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

const VariantRun* runOf(const Measurement& measurement, Variant variant) {
  for (const VariantRun& run : measurement.runs) {
    if (run.variant == variant) return &run;
  }
  return nullptr;
}

std::vector<double> sampleValues(const VariantRun* run, double (*field)(const StepSample&)) {
  std::vector<double> result;
  if (run == nullptr) return result;
  for (const StepSample& sample : run->samples) result.push_back(field(sample));
  return result;
}
double millisecondsOf(const StepSample& sample) { return sample.milliseconds; }
double nodesOf(const StepSample& sample) { return static_cast<double>(sample.nodes); }

double medianOf(const VariantRun* run, double (*field)(const StepSample&)) {
  return median(sampleValues(run, field));
}

int mismatchesOf(const Measurement& measurement, const VariantRun& run) {
  const VariantRun* reference = referenceOf(measurement);
  if (reference == nullptr || !isExact(run.variant)) return 0;
  int mismatches = 0;
  for (const StepSample& sample : run.samples) {
    const StepSample* expected = sampleAt(*reference, sample.step);
    if (expected != nullptr && !sameOutcome(*expected, sample)) ++mismatches;
  }
  return mismatches;
}

std::vector<double> descentRatios(const Measurement& measurement) {
  std::vector<double> ratios;
  const VariantRun* reference = referenceOf(measurement);
  const VariantRun* descent = runOf(measurement, Variant::kCoordinateDescent);
  if (reference == nullptr || descent == nullptr) return ratios;
  for (const StepSample& sample : descent->samples) {
    const StepSample* exact = sampleAt(*reference, sample.step);
    if (exact != nullptr && std::isfinite(exact->score) && exact->score > 0.0 &&
        std::isfinite(sample.score)) {
      ratios.push_back(sample.score / exact->score);
    }
  }
  return ratios;
}

AnytimeSummary anytimeSummary(const BenchRun& run) {
  AnytimeSummary summary;
  std::vector<double> ratios, gain_ratios;
  for (const AnytimeStep& step : run.anytime) {
    summary.max_late_ms =
        std::max(summary.max_late_ms, step.short_milliseconds - 1e3 * run.short_deadline);
    if (step.long_result.objective > 0.0) {
      ratios.push_back(step.short_result.objective / step.long_result.objective);
    }
    const double long_gain = step.long_log_det - step.root_log_det;
    if (long_gain > 0.0) {
      gain_ratios.push_back((step.short_log_det - step.root_log_det) / long_gain);
    }
  }
  summary.min_ratio = quantile(ratios, 0.0);
  summary.median_ratio = median(ratios);
  summary.min_gain_ratio = quantile(gain_ratios, 0.0);
  summary.median_gain_ratio = median(gain_ratios);
  return summary;
}

std::string deadlineCaseName(const DeadlineCase& configuration) {
  return std::string(configuration.team_search == TeamSearch::kExact ? "exact" : "CD") +
         (configuration.refine ? " + Ipopt" : "");
}

std::vector<double> latenessOf(const DeadlineRun& run, bool bound_only) {
  std::vector<double> late;
  for (const DeadlineSample& sample : run.samples) {
    if (!bound_only || sample.deadline_bound) late.push_back(sample.late_milliseconds);
  }
  return late;
}

std::vector<BenchTarget> benchTargets(const BenchRun& run) {
  std::vector<BenchTarget> result;
  const Measurement* paper = cellOf(run, 2, 5, 3);
  const double paper_ms =
      paper ? medianOf(runOf(*paper, Variant::kBranchAndBound), millisecondsOf) : std::nan("");
  result.push_back({"paper geolocation (n = 2, m = 3, N = 5) exact, median <= 1 ms",
                    fixedText(paper_ms, 3) + " ms (branch and bound)",
                    verdict(std::isfinite(paper_ms), paper_ms <= 1.0)});
  const double speed_up = paper ? medianSpeedUp(runOf(*paper, Variant::kNaiveRollouts),
                                                runOf(*paper, Variant::kBranchAndBound))
                                : std::nan("");
  result.push_back({"paper geolocation >= 20x faster than naive rollouts beside it",
                    fixedText(speed_up, 1) + "x (median of per-step ratios)",
                    verdict(std::isfinite(speed_up), speed_up >= 20.0)});
  const Measurement* larger = cellOf(run, 3, 5, 10);
  const double larger_ms =
      larger ? medianOf(runOf(*larger, Variant::kBranchAndBound), millisecondsOf) : std::nan("");
  result.push_back({"n = 3, m = 10, N = 5 exact, median <= 200 ms",
                    fixedText(larger_ms, 3) + " ms (branch and bound)",
                    verdict(std::isfinite(larger_ms), larger_ms <= 200.0)});
  const AnytimeSummary anytime = anytimeSummary(run);
  const bool anytime_measured = !run.anytime.empty();
  char deadlines[128];
  std::snprintf(deadlines, sizeof(deadlines), "%g s deadline vs %g s", run.short_deadline,
                run.long_deadline);
  result.push_back(
      {"n = 8, m = 40, N = 5 anytime (" + std::string(deadlines) + "): never late",
       "max " + fixedText(std::max(anytime.max_late_ms, 0.0), 3) + " ms past the deadline",
       verdict(anytime_measured, anytime.max_late_ms <= 0.0)});
  result.push_back({"n = 8, m = 40 anytime objective >= 95% of the long run's",
                    "min eig: min " + fixedText(100.0 * anytime.min_ratio, 2) + "%, median " +
                        fixedText(100.0 * anytime.median_ratio, 2) + "%; log det gain: min " +
                        fixedText(100.0 * anytime.min_gain_ratio, 2) + "%",
                    verdict(std::isfinite(anytime.min_ratio), anytime.min_ratio >= 0.95)});
  const double splam_ms =
      run.splam.runs.empty() ? std::nan("")
                             : medianOf(runOf(run.splam, Variant::kExhaustiveTree), millisecondsOf);
  result.push_back({"SPLAM, 20 features, N = 7, median <= 20 ms",
                    fixedText(splam_ms, 3) + " ms (" + std::to_string(run.splam.workload.targets) +
                        " features mapped)",
                    verdict(std::isfinite(splam_ms), splam_ms <= 20.0)});
  // Threads on the plain trees long enough (>= 100 ms on one thread) that starting a thread,
  // which waits for a free core on a shared machine, does not dominate.
  std::vector<double> thread_ratios;
  std::string where;
  for (const Measurement& measurement : run.grid) {
    const VariantRun* one = runOf(measurement, Variant::kExhaustiveTree);
    const VariantRun* two = runOf(measurement, Variant::kExhaustiveTreeTwoThreads);
    if (one == nullptr || two == nullptr || !(medianOf(one, millisecondsOf) >= 100.0)) continue;
    for (const StepSample& sample : two->samples) {
      const StepSample* baseline = sampleAt(*one, sample.step);
      if (baseline != nullptr && sample.milliseconds > 0.0) {
        thread_ratios.push_back(baseline->milliseconds / sample.milliseconds);
      }
    }
    const Workload& w = measurement.workload;
    where += std::string(where.empty() ? "" : "; ") + "n = " + std::to_string(w.robots) +
             ", N = " + std::to_string(w.horizon) + ", m = " + std::to_string(w.targets) + ": " +
             fixedText(medianSpeedUp(one, two), 2) + "x";
  }
  const double threads = median(thread_ratios);
  result.push_back({"two threads >= 1.8x one on the exhaustive tree",
                    fixedText(threads, 2) + "x, median of " + std::to_string(thread_ratios.size()) +
                        " steps of trees >= 100 ms (" +
                        (where.empty() ? std::string("none measured") : where) + ")",
                    verdict(std::isfinite(threads), threads >= 1.8)});
  const double late = maxDeadlineLateness(run);
  std::size_t calls = 0;
  for (const DeadlineRun& deadline_run : run.deadlines) calls += deadline_run.samples.size();
  result.push_back({"every deadline met to within 10 ms, with and without Ipopt",
                    "max " + fixedText(late, 3) + " ms past the deadline over " +
                        std::to_string(calls) + " planning calls",
                    verdict(std::isfinite(late), late <= kDeadlineTolerance)});
  return result;
}

double maxDeadlineLateness(const BenchRun& run) {
  std::vector<double> late;
  for (const DeadlineRun& deadline_run : run.deadlines) {
    const std::vector<double> all = latenessOf(deadline_run, false);
    late.insert(late.end(), all.begin(), all.end());
  }
  return quantile(late, 1.0);
}

int exactMismatches(const BenchRun& run) {
  int mismatches = 0;
  for (const Measurement& measurement : run.grid) {
    for (const VariantRun& variant_run : measurement.runs) {
      mismatches += mismatchesOf(measurement, variant_run);
    }
  }
  for (const VariantRun& variant_run : run.splam.runs) {
    mismatches += mismatchesOf(run.splam, variant_run);
  }
  return mismatches;
}

std::vector<ReportTable> benchTables(const BenchRun& run) {
  std::vector<ReportTable> tables = {targetTable(run), gridTable(run)};
  if (!run.splam.runs.empty()) {
    tables.push_back(variantTable(run.splam, "SPLAM, N = " + std::to_string(run.splam_horizon) +
                                                 ", Nw = 3, " +
                                                 std::to_string(run.splam.workload.targets) +
                                                 " features mapped: planning time per step"));
  }
  if (!run.anytime.empty()) tables.push_back(anytimeTable(run));
  if (!run.anytime_profile.empty()) tables.push_back(anytimeProfileTable(run));
  if (!run.deadlines.empty()) tables.push_back(deadlineTable(run));
  return tables;
}

}  // namespace igmpc::bench
