// SPDX-License-Identifier: Apache-2.0
#include "bench_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <thread>

#include "igmpc/report/experiment_report.h"
#include "igmpc/report/line_chart.h"
#include "igmpc/report/markdown_table.h"
#include "igmpc/report/report_content.h"
#include "igmpc/report/text_file.h"

namespace igmpc::cli {
namespace {

using bench::Measurement;
using bench::StepSample;
using bench::Variant;
using bench::VariantRun;

constexpr Variant kVariants[] = {Variant::kNaiveRollouts,
                                 Variant::kExhaustiveTree,
                                 Variant::kExhaustiveTreeTwoThreads,
                                 Variant::kBranchAndBound,
                                 Variant::kBranchAndBoundTwoThreads,
                                 Variant::kCoordinateDescent};

std::string fixed(double value, int decimals) {
  if (!std::isfinite(value)) return "-";
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

/// Every digit of a double, so files can be compared for exact equality.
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

std::vector<double> values(const VariantRun* run, double (*field)(const StepSample&)) {
  std::vector<double> result;
  if (run == nullptr) return result;
  for (const StepSample& sample : run->samples) result.push_back(field(sample));
  return result;
}
double millisecondsOf(const StepSample& sample) { return sample.milliseconds; }
double nodesOf(const StepSample& sample) { return static_cast<double>(sample.nodes); }

double medianOf(const VariantRun* run, double (*field)(const StepSample&)) {
  return bench::median(values(run, field));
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
  return bench::median(ratios);
}

bool sameOutcome(const StepSample& a, const StepSample& b) {
  if (a.status != b.status) return false;
  // The naive baseline keeps no prefix of an infeasible horizon; only the status is compared.
  return a.status == PlannerStatus::kInfeasible || a.score == b.score;
}

int mismatchesOf(const Measurement& measurement, const VariantRun& run) {
  const VariantRun* reference = referenceOf(measurement);
  if (reference == nullptr || !bench::isExact(run.variant)) return 0;
  int mismatches = 0;
  for (const StepSample& sample : run.samples) {
    const StepSample* expected = sampleAt(*reference, sample.step);
    if (expected != nullptr && !sameOutcome(*expected, sample)) ++mismatches;
  }
  return mismatches;
}

/// Per step, coordinate descent's objective over the exact one (where the exact one is > 0).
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

const Measurement* cellOf(const BenchRun& run, int robots, int horizon, int targets) {
  for (const Measurement& measurement : run.grid) {
    const bench::Workload& w = measurement.workload;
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
    const bench::Workload& w = measurement.workload;
    std::vector<std::string> row = {std::to_string(w.robots), std::to_string(w.horizon),
                                    std::to_string(w.targets), fixed(w.sequences, 0)};
    for (Variant variant : kVariants) {
      row.push_back(fixed(medianOf(runOf(measurement, variant), millisecondsOf), 3));
    }
    for (Variant variant : {Variant::kNaiveRollouts, Variant::kExhaustiveTree,
                            Variant::kBranchAndBound, Variant::kCoordinateDescent}) {
      row.push_back(fixed(medianOf(runOf(measurement, variant), nodesOf), 0));
    }
    const std::vector<double> ratios = descentRatios(measurement);
    row.push_back(ratios.empty() ? "-"
                                 : fixed(bench::median(ratios), 4) + ", " +
                                       fixed(bench::quantile(ratios, 0.0), 4));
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
    const std::vector<double> times = values(&run, millisecondsOf);
    table.rows.push_back({bench::variantName(run.variant), std::to_string(run.samples.size()),
                          fixed(bench::median(times), 3), fixed(bench::quantile(times, 0.9), 3),
                          fixed(bench::quantile(times, 1.0), 3), fixed(medianOf(&run, nodesOf), 0),
                          std::to_string(mismatchesOf(measurement, run))});
  }
  return table;
}

struct AnytimeSummary {
  double max_late_ms = 0.0;  ///< Largest time past the short deadline.
  double min_ratio = std::nan("");
  double median_ratio = std::nan("");
  /// Per step, the short plan's log det gain over the root divided by the long plan's.
  double min_gain_ratio = std::nan("");
  double median_gain_ratio = std::nan("");
};

AnytimeSummary anytimeSummary(const BenchRun& run) {
  AnytimeSummary summary;
  std::vector<double> ratios, gain_ratios;
  for (const bench::AnytimeStep& step : run.anytime) {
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
  summary.min_ratio = bench::quantile(ratios, 0.0);
  summary.median_ratio = bench::median(ratios);
  summary.min_gain_ratio = bench::quantile(gain_ratios, 0.0);
  summary.median_gain_ratio = bench::median(gain_ratios);
  return summary;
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
    for (const bench::AnytimeStep& step : run.anytime) {
      const CoordinateDescentResult& result = which == 0 ? step.short_result : step.long_result;
      gains.push_back((which == 0 ? step.short_log_det : step.long_log_det) - step.root_log_det);
      const double milliseconds = which == 0 ? step.short_milliseconds : step.long_milliseconds;
      times.push_back(milliseconds);
      rounds.push_back(result.rounds);
      objectives.push_back(result.objective);
      converged += result.status == CoordinateDescentStatus::kConverged ? 1 : 0;
      late = std::max(late, milliseconds - 1e3 * deadline);
    }
    table.rows.push_back({fixed(deadline, 2), std::to_string(run.anytime.size()),
                          fixed(bench::median(times), 3), fixed(bench::quantile(times, 1.0), 3),
                          fixed(std::max(late, 0.0), 3), fixed(bench::median(rounds), 1),
                          std::to_string(converged), exactText(bench::median(objectives)),
                          fixed(bench::median(gains), 4)});
  }
  return table;
}

/// How late a planner may answer [ms] (docs/performance.md, "Deadlines").
constexpr double kDeadlineTolerance = 10.0;

struct Target {
  std::string name;
  std::string measured;
  std::string met;  ///< "yes", "no" or "not measured".
};

std::string verdict(bool measured, bool met) {
  return !measured ? "not measured" : (met ? "yes" : "no");
}

std::vector<Target> targets(const BenchRun& run) {
  std::vector<Target> result;
  const Measurement* paper = cellOf(run, 2, 5, 3);
  const double paper_ms =
      paper ? medianOf(runOf(*paper, Variant::kBranchAndBound), millisecondsOf) : std::nan("");
  result.push_back({"paper geolocation (n = 2, m = 3, N = 5) exact, median <= 1 ms",
                    fixed(paper_ms, 3) + " ms (branch and bound)",
                    verdict(std::isfinite(paper_ms), paper_ms <= 1.0)});
  const double speed_up = paper ? medianSpeedUp(runOf(*paper, Variant::kNaiveRollouts),
                                                runOf(*paper, Variant::kBranchAndBound))
                                : std::nan("");
  result.push_back({"paper geolocation >= 20x faster than naive rollouts beside it",
                    fixed(speed_up, 1) + "x (median of per-step ratios)",
                    verdict(std::isfinite(speed_up), speed_up >= 20.0)});
  const Measurement* larger = cellOf(run, 3, 5, 10);
  const double larger_ms =
      larger ? medianOf(runOf(*larger, Variant::kBranchAndBound), millisecondsOf) : std::nan("");
  result.push_back({"n = 3, m = 10, N = 5 exact, median <= 200 ms",
                    fixed(larger_ms, 3) + " ms (branch and bound)",
                    verdict(std::isfinite(larger_ms), larger_ms <= 200.0)});
  const AnytimeSummary anytime = anytimeSummary(run);
  const bool anytime_measured = !run.anytime.empty();
  char deadlines[128];
  std::snprintf(deadlines, sizeof(deadlines), "%g s deadline vs %g s", run.short_deadline,
                run.long_deadline);
  result.push_back({"n = 8, m = 40, N = 5 anytime (" + std::string(deadlines) + "): never late",
                    "max " + fixed(std::max(anytime.max_late_ms, 0.0), 3) + " ms past the deadline",
                    verdict(anytime_measured, anytime.max_late_ms <= 0.0)});
  result.push_back({"n = 8, m = 40 anytime objective >= 95% of the long run's",
                    "min eig: min " + fixed(100.0 * anytime.min_ratio, 2) + "%, median " +
                        fixed(100.0 * anytime.median_ratio, 2) + "%; log det gain: min " +
                        fixed(100.0 * anytime.min_gain_ratio, 2) + "%",
                    verdict(std::isfinite(anytime.min_ratio), anytime.min_ratio >= 0.95)});
  const double splam_ms =
      run.splam.runs.empty() ? std::nan("")
                             : medianOf(runOf(run.splam, Variant::kExhaustiveTree), millisecondsOf);
  result.push_back({"SPLAM, 20 features, N = 7, median <= 20 ms",
                    fixed(splam_ms, 3) + " ms (" + std::to_string(run.splam.workload.targets) +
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
    const bench::Workload& w = measurement.workload;
    where += std::string(where.empty() ? "" : "; ") + "n = " + std::to_string(w.robots) +
             ", N = " + std::to_string(w.horizon) + ", m = " + std::to_string(w.targets) + ": " +
             fixed(medianSpeedUp(one, two), 2) + "x";
  }
  const double threads = bench::median(thread_ratios);
  result.push_back({"two threads >= 1.8x one on the exhaustive tree",
                    fixed(threads, 2) + "x, median of " + std::to_string(thread_ratios.size()) +
                        " steps of trees >= 100 ms (" +
                        (where.empty() ? std::string("none measured") : where) + ")",
                    verdict(std::isfinite(threads), threads >= 1.8)});
  const double late = maxDeadlineLateness(run);
  std::size_t calls = 0;
  for (const bench::DeadlineRun& deadline_run : run.deadlines) calls += deadline_run.samples.size();
  result.push_back({"every deadline met to within 10 ms, with and without Ipopt",
                    "max " + fixed(late, 3) + " ms past the deadline over " +
                        std::to_string(calls) + " planning calls",
                    verdict(std::isfinite(late), late <= kDeadlineTolerance)});
  return result;
}

ReportTable targetTable(const BenchRun& run) {
  ReportTable table;
  table.caption = "Targets (this run)";
  table.header = {"target", "measured", "met"};
  for (const Target& target : targets(run)) {
    table.rows.push_back({target.name, target.measured, target.met});
  }
  return table;
}

/// One SVG of median time (or nodes) against one axis, the other two held.
struct Figure {
  std::string file;
  std::string caption;
  std::string svg;
};

std::optional<Figure> againstAxis(const BenchRun& run, const std::string& axis, int first,
                                  int second, bool nodes) {
  // axis "N": first = n, second = m; "n": first = N, second = m; "m": first = n, second = N.
  LineChart chart;
  std::string held;
  for (Variant variant : kVariants) {
    if (nodes && (variant == Variant::kExhaustiveTreeTwoThreads ||
                  variant == Variant::kBranchAndBoundTwoThreads)) {
      continue;  // the same nodes as one thread
    }
    LineSeries series;
    series.name = bench::variantName(variant);
    for (const Measurement& measurement : run.grid) {
      const bench::Workload& w = measurement.workload;
      double x = 0.0;
      if (axis == "N" && w.robots == first && w.targets == second) {
        x = w.horizon;
      } else if (axis == "n" && w.horizon == first && w.targets == second) {
        x = w.robots;
      } else if (axis == "m" && w.robots == first && w.horizon == second) {
        x = w.targets;
      } else {
        continue;
      }
      const double y = medianOf(runOf(measurement, variant), nodes ? nodesOf : millisecondsOf);
      if (std::isfinite(y) && y > 0.0) series.points.emplace_back(x, y);
    }
    std::sort(series.points.begin(), series.points.end());
    if (!series.points.empty()) chart.series.push_back(series);
  }
  if (chart.series.empty()) return std::nullopt;
  if (axis == "N") {
    held = "n = " + std::to_string(first) + ", m = " + std::to_string(second);
    chart.x_label = "horizon N";
  } else if (axis == "n") {
    held = "N = " + std::to_string(first) + ", m = " + std::to_string(second);
    chart.x_label = "robots n";
  } else {
    held = "n = " + std::to_string(first) + ", N = " + std::to_string(second);
    chart.x_label = "targets m";
  }
  const std::string quantity = nodes ? "nodes expanded" : "planning time per step";
  chart.title = quantity + " (" + held + ")";
  chart.y_label = nodes ? "median nodes expanded" : "median planning time [ms]";
  chart.y_scale = AxisScale::kLog;
  const std::string name = axis == "N" ? "horizon" : axis == "n" ? "robots" : "targets";
  Figure figure;
  figure.file = std::string(nodes ? "nodes" : "planning_time") + "_vs_" + name + ".svg";
  figure.caption = "Median " + quantity + " against " + chart.x_label + ", " + held +
                   ", Nw = 3 (log scale; missing points were not run)";
  figure.svg = lineChartSvg(chart);
  return figure;
}

std::optional<Figure> anytimeFigure(const BenchRun& run) {
  if (run.anytime_profile.empty()) return std::nullopt;
  LineChart chart;
  chart.title = "Anytime planner (n = " + std::to_string(run.anytime_robots) +
                ", m = " + std::to_string(run.anytime_targets) +
                ", N = " + std::to_string(run.anytime_horizon) + ")";
  chart.x_label = "deadline [s]";
  chart.y_label = "log det gain";
  chart.x_scale = AxisScale::kLog;
  LineSeries series;
  series.name = "first step of the mission";
  for (const bench::AnytimePoint& point : run.anytime_profile) {
    series.points.emplace_back(point.deadline, point.log_det_gain);
  }
  chart.series.push_back(series);
  Figure figure;
  figure.file = "anytime_profile.svg";
  figure.caption =
      "Anytime planner: log det of the plan's predicted information over the "
      "root's against the deadline (min eig stays at the prior's: no plan sees all " +
      std::to_string(run.anytime_targets) + " targets)";
  figure.svg = lineChartSvg(chart);
  return figure;
}

ReportTable anytimeProfileTable(const BenchRun& run) {
  ReportTable table;
  table.caption = "Anytime coordinate descent on the first step under each deadline";
  table.header = {"deadline s", "ms", "status", "rounds", "min eig", "log det gain"};
  for (const bench::AnytimePoint& point : run.anytime_profile) {
    char deadline[32];
    std::snprintf(deadline, sizeof(deadline), "%g", point.deadline);
    table.rows.push_back({deadline, fixed(point.milliseconds, 3),
                          coordinateDescentStatusName(point.result.status),
                          std::to_string(point.result.rounds), exactText(point.result.objective),
                          fixed(point.log_det_gain, 4)});
  }
  return table;
}

std::string deadlineCaseName(const bench::DeadlineCase& configuration) {
  return std::string(configuration.team_search == TeamSearch::kExact ? "exact" : "CD") +
         (configuration.refine ? " + Ipopt" : "");
}

std::vector<double> latenessOf(const bench::DeadlineRun& run, bool bound_only) {
  std::vector<double> late;
  for (const bench::DeadlineSample& sample : run.samples) {
    if (!bound_only || sample.deadline_bound) late.push_back(sample.late_milliseconds);
  }
  return late;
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
  for (const bench::DeadlineRun& deadline_run : run.deadlines) {
    const bench::DeadlineCase& c = deadline_run.configuration;
    int bound = 0, accepted = 0, skipped = 0, tried = 0, over = 0;
    for (const bench::DeadlineSample& sample : deadline_run.samples) {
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
                          fixed(bench::median(late), 3), fixed(bench::quantile(late, 0.9), 3),
                          fixed(bench::quantile(late, 1.0), 3), std::to_string(over)});
  }
  return table;
}

/// Lower edge of the lateness figure [ms]: earlier calls are drawn there.
constexpr double kFigureEarliest = -25.0;

/// Quantile plot of the lateness of the calls the deadline bound, per planner.
std::optional<Figure> deadlineFigure(const BenchRun& run) {
  LineChart chart;
  chart.title = "Planning calls ended by their deadline";
  chart.x_label = "fraction of those calls";
  chart.y_label = "planning time - deadline [ms]";
  chart.reference_y = kDeadlineTolerance;
  chart.reference_label = "10 ms tolerance";
  for (TeamSearch search : {TeamSearch::kExact, TeamSearch::kCoordinateDescent}) {
    for (bool refine : {false, true}) {
      std::vector<double> late;
      std::string name;
      for (const bench::DeadlineRun& deadline_run : run.deadlines) {
        if (deadline_run.configuration.team_search != search ||
            deadline_run.configuration.refine != refine) {
          continue;
        }
        name = deadlineCaseName(deadline_run.configuration);
        const std::vector<double> bound = latenessOf(deadline_run, true);
        late.insert(late.end(), bound.begin(), bound.end());
      }
      if (late.empty()) continue;
      std::sort(late.begin(), late.end());
      LineSeries series;
      series.name = name + " (" + std::to_string(late.size()) + " calls)";
      for (std::size_t k = 0; k < late.size(); ++k) {
        series.points.emplace_back((k + 1.0) / static_cast<double>(late.size()),
                                   std::max(late[k], kFigureEarliest));
      }
      chart.series.push_back(std::move(series));
    }
  }
  if (chart.series.empty()) return std::nullopt;
  Figure figure;
  figure.file = "deadline_lateness.svg";
  figure.caption =
      "Every planning call the deadline ended (the search timed out or the refinement was cut "
      "short), sorted: how long after its deadline it returned (calls more than 25 ms early, "
      "mostly refinements not started because their set-up would not end in time, are drawn at "
      "-25 ms); all generated teams and deadlines pooled per planner";
  figure.svg = lineChartSvg(chart);
  return figure;
}

std::string deadlinesCsv(const BenchRun& run) {
  std::ostringstream csv;
  csv << "robots,targets,planner,refine,deadline_s,step,milliseconds,late_ms,status,refinement,"
         "refinement_accepted,deadline_bound\n";
  for (const bench::DeadlineRun& deadline_run : run.deadlines) {
    const bench::DeadlineCase& c = deadline_run.configuration;
    for (const bench::DeadlineSample& sample : deadline_run.samples) {
      csv << c.robots << "," << c.targets << "," << teamSearchName(c.team_search) << ","
          << (c.refine ? 1 : 0) << "," << exactText(c.deadline) << "," << sample.step << ","
          << fixed(sample.milliseconds, 4) << "," << fixed(sample.late_milliseconds, 4) << ","
          << plannerStatusName(sample.status) << ","
          << (sample.refinement ? refinementStatusName(*sample.refinement) : "") << ","
          << (sample.refinement_accepted ? 1 : 0) << "," << (sample.deadline_bound ? 1 : 0) << "\n";
    }
  }
  return csv.str();
}

std::string benchCsv(const BenchRun& run) {
  std::ostringstream csv;
  csv << "section,robots,horizon,targets,sequences,variant,exact,steps,median_ms,p90_ms,max_ms,"
         "median_nodes,plans_differing,objective_ratio_median,objective_ratio_min,max_late_ms,"
         "median_rounds\n";
  auto measurementRows = [&](const Measurement& measurement) {
    const bench::Workload& w = measurement.workload;
    for (const VariantRun& variant_run : measurement.runs) {
      const std::vector<double> times = values(&variant_run, millisecondsOf);
      const std::vector<double> ratios = variant_run.variant == Variant::kCoordinateDescent
                                             ? descentRatios(measurement)
                                             : std::vector<double>{};
      csv << w.section << "," << w.robots << "," << w.horizon << "," << w.targets << ","
          << fixed(w.sequences, 0) << "," << bench::variantName(variant_run.variant) << ","
          << (bench::isExact(variant_run.variant) ? 1 : 0) << "," << variant_run.samples.size()
          << "," << fixed(bench::median(times), 4) << "," << fixed(bench::quantile(times, 0.9), 4)
          << "," << fixed(bench::quantile(times, 1.0), 4) << ","
          << fixed(medianOf(&variant_run, nodesOf), 0) << ","
          << mismatchesOf(measurement, variant_run) << "," << fixed(bench::median(ratios), 6) << ","
          << fixed(bench::quantile(ratios, 0.0), 6) << ",,\n";
    }
  };
  for (const Measurement& measurement : run.grid) measurementRows(measurement);
  if (!run.splam.runs.empty()) measurementRows(run.splam);
  if (!run.anytime.empty()) {
    const AnytimeSummary summary = anytimeSummary(run);
    for (int which = 0; which < 2; ++which) {
      std::vector<double> times, rounds;
      double late = 0.0;
      const double deadline = which == 0 ? run.short_deadline : run.long_deadline;
      for (const bench::AnytimeStep& step : run.anytime) {
        const double milliseconds = which == 0 ? step.short_milliseconds : step.long_milliseconds;
        times.push_back(milliseconds);
        rounds.push_back((which == 0 ? step.short_result : step.long_result).rounds);
        late = std::max(late, milliseconds - 1e3 * deadline);
      }
      char variant[96];
      std::snprintf(variant, sizeof(variant), "coordinate descent deadline %g s", deadline);
      csv << "anytime," << run.anytime_robots << "," << run.anytime_horizon << ","
          << run.anytime_targets << ","
          << fixed(std::pow(3.0, run.anytime_horizon * run.anytime_robots), 0) << "," << variant
          << ",0," << run.anytime.size() << "," << fixed(bench::median(times), 4) << ","
          << fixed(bench::quantile(times, 0.9), 4) << "," << fixed(bench::quantile(times, 1.0), 4)
          << ",,," << (which == 0 ? fixed(summary.median_ratio, 6) : "") << ","
          << (which == 0 ? fixed(summary.min_ratio, 6) : "") << "," << fixed(std::max(late, 0.0), 4)
          << "," << fixed(bench::median(rounds), 1) << "\n";
    }
  }
  return csv.str();
}

std::string plansCsv(const BenchRun& run) {
  std::ostringstream csv;
  csv << "section,robots,horizon,targets,step,variant,exact,status,objective,milliseconds,nodes\n";
  auto rows = [&](const Measurement& measurement) {
    const bench::Workload& w = measurement.workload;
    for (const VariantRun& variant_run : measurement.runs) {
      for (const StepSample& sample : variant_run.samples) {
        csv << w.section << "," << w.robots << "," << w.horizon << "," << w.targets << ","
            << sample.step << "," << bench::variantName(variant_run.variant) << ","
            << (bench::isExact(variant_run.variant) ? 1 : 0) << ","
            << plannerStatusName(sample.status) << ","
            << (sample.status == PlannerStatus::kInfeasible ? "none" : exactText(sample.score))
            << "," << fixed(sample.milliseconds, 4) << "," << sample.nodes << "\n";
      }
    }
  };
  for (const Measurement& measurement : run.grid) rows(measurement);
  if (!run.splam.runs.empty()) rows(run.splam);
  return csv.str();
}

}  // namespace

double maxDeadlineLateness(const BenchRun& run) {
  std::vector<double> late;
  for (const bench::DeadlineRun& deadline_run : run.deadlines) {
    const std::vector<double> all = latenessOf(deadline_run, false);
    late.insert(late.end(), all.begin(), all.end());
  }
  return bench::quantile(late, 1.0);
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

std::string writeBenchReport(const BenchRun& run, const std::string& directory) {
  std::vector<Figure> figures;
  auto add = [&](std::optional<Figure> figure) {
    if (figure) figures.push_back(std::move(*figure));
  };
  add(againstAxis(run, "N", 2, 3, false));
  add(againstAxis(run, "n", 3, 10, false));
  add(againstAxis(run, "m", 2, 5, false));
  add(againstAxis(run, "N", 2, 3, true));
  add(againstAxis(run, "n", 3, 10, true));
  add(anytimeFigure(run));
  add(deadlineFigure(run));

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

  std::ostringstream markdown;
  markdown << "# igmpc bench\n\n"
           << "Command: `" << run.command << "`, from " << run.started << " to " << run.finished
           << ", " << std::thread::hardware_concurrency() << " hardware threads. "
           << "Every planner is given the same problem at every step of a closed-loop mission, "
           << "one after the other (the mission follows branch and bound's plan); times are the "
           << "wall clock of one planning call without a deadline; the naive rollouts and plain "
           << "trees run on the first " << run.grid_options.slow_steps << " of "
           << run.grid_options.steps << " steps, and only up to "
           << fixed(run.grid_options.max_naive_sequences, 0) << " and "
           << fixed(run.grid_options.max_tree_sequences, 0)
           << " sequences. Coordinate descent (CD) is not exact: its column is its objective over "
              "the exact one. Nodes count the last search of a step after any horizon doubling "
              "(naive: single steps expanded; CD: every robot search of the step).\n\n";
  if (!run.grid.empty()) {
    markdown << "Load average (1 min) " << run.grid.front().load_before << " at the start, "
             << run.grid.back().load_after << " after the grid.\n\n";
  }
  if (!run.deadlines.empty()) {
    markdown << "The deadline runs plan every step of their mission under the deadline (the "
                "deadline is set when the planning call starts; the time is that call's wall "
                "clock); load average (1 min) "
             << run.deadlines.front().load_before << " at the start, "
             << run.deadlines.back().load_after << " at the end.\n\n";
  }
  for (const ReportTable& table : tables) markdown << markdownTable(table, 3);
  if (!run.anytime.empty()) {
    const AnytimeSummary summary = anytimeSummary(run);
    markdown << "Objective (min eig) of the short-deadline plan over the long-deadline plan of "
                "the same step: min "
             << fixed(summary.min_ratio, 4) << ", median " << fixed(summary.median_ratio, 4)
             << ". Gain of log det of the predicted information over the root, short over long "
                "(what the tie-break gathers while min eig is flat): min "
             << fixed(summary.min_gain_ratio, 4) << ", median "
             << fixed(summary.median_gain_ratio, 4) << ".\n\n";
  }
  markdown << "Figures:";
  for (const Figure& figure : figures) markdown << " `" << figure.file << "`";
  markdown << "; plans.csv holds every planning call.\n";

  writeTextFile(directory + "/bench.csv", benchCsv(run));
  writeTextFile(directory + "/plans.csv", plansCsv(run));
  writeTextFile(directory + "/deadlines.csv", deadlinesCsv(run));
  writeTextFile(directory + "/bench.md", markdown.str());
  std::vector<ReportFigure> report_figures;
  for (const Figure& figure : figures) {
    writeTextFile(directory + "/" + figure.file, figure.svg);
    report_figures.push_back({figure.caption, figure.svg});
  }
  const ReportParameters parameters = {
      {"command", run.command},
      {"started", run.started},
      {"finished", run.finished},
      {"hardware threads", std::to_string(std::thread::hardware_concurrency())},
      {"steps per workload", std::to_string(run.grid_options.steps)},
      {"steps of the slow planners", std::to_string(run.grid_options.slow_steps)}};
  writeTextFile(directory + "/report.html",
                experimentReportHtml("igmpc bench: planning time per step", parameters, tables,
                                     report_figures));
  return markdown.str();
}

}  // namespace igmpc::cli
