// SPDX-License-Identifier: Apache-2.0
#include "igmpc/bench/bench_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <thread>

#include "igmpc/bench/bench_summary.h"
#include "igmpc/report/experiment_report.h"
#include "igmpc/report/line_chart.h"
#include "igmpc/report/markdown_table.h"
#include "igmpc/report/report_content.h"
#include "igmpc/report/text_file.h"

namespace igmpc::bench {
namespace {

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
    series.name = variantName(variant);
    for (const Measurement& measurement : run.grid) {
      const Workload& w = measurement.workload;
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
  for (const AnytimePoint& point : run.anytime_profile) {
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
      for (const DeadlineRun& deadline_run : run.deadlines) {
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
  for (const DeadlineRun& deadline_run : run.deadlines) {
    const DeadlineCase& c = deadline_run.configuration;
    for (const DeadlineSample& sample : deadline_run.samples) {
      csv << c.robots << "," << c.targets << "," << teamSearchName(c.team_search) << ","
          << (c.refine ? 1 : 0) << "," << exactText(c.deadline) << "," << sample.step << ","
          << fixedText(sample.milliseconds, 4) << "," << fixedText(sample.late_milliseconds, 4)
          << "," << plannerStatusName(sample.status) << ","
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
    const Workload& w = measurement.workload;
    for (const VariantRun& variant_run : measurement.runs) {
      const std::vector<double> times = sampleValues(&variant_run, millisecondsOf);
      const std::vector<double> ratios = variant_run.variant == Variant::kCoordinateDescent
                                             ? descentRatios(measurement)
                                             : std::vector<double>{};
      csv << w.section << "," << w.robots << "," << w.horizon << "," << w.targets << ","
          << fixedText(w.sequences, 0) << "," << variantName(variant_run.variant) << ","
          << (isExact(variant_run.variant) ? 1 : 0) << "," << variant_run.samples.size() << ","
          << fixedText(median(times), 4) << "," << fixedText(quantile(times, 0.9), 4) << ","
          << fixedText(quantile(times, 1.0), 4) << ","
          << fixedText(medianOf(&variant_run, nodesOf), 0) << ","
          << mismatchesOf(measurement, variant_run) << "," << fixedText(median(ratios), 6) << ","
          << fixedText(quantile(ratios, 0.0), 6) << ",,\n";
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
      for (const AnytimeStep& step : run.anytime) {
        const double milliseconds = which == 0 ? step.short_milliseconds : step.long_milliseconds;
        times.push_back(milliseconds);
        rounds.push_back((which == 0 ? step.short_result : step.long_result).rounds);
        late = std::max(late, milliseconds - 1e3 * deadline);
      }
      char variant[96];
      std::snprintf(variant, sizeof(variant), "coordinate descent deadline %g s", deadline);
      csv << "anytime," << run.anytime_robots << "," << run.anytime_horizon << ","
          << run.anytime_targets << ","
          << fixedText(std::pow(3.0, run.anytime_horizon * run.anytime_robots), 0) << "," << variant
          << ",0," << run.anytime.size() << "," << fixedText(median(times), 4) << ","
          << fixedText(quantile(times, 0.9), 4) << "," << fixedText(quantile(times, 1.0), 4)
          << ",,," << (which == 0 ? fixedText(summary.median_ratio, 6) : "") << ","
          << (which == 0 ? fixedText(summary.min_ratio, 6) : "") << ","
          << fixedText(std::max(late, 0.0), 4) << "," << fixedText(median(rounds), 1) << "\n";
    }
  }
  return csv.str();
}

std::string plansCsv(const BenchRun& run) {
  std::ostringstream csv;
  csv << "section,robots,horizon,targets,step,variant,exact,status,objective,milliseconds,nodes\n";
  auto rows = [&](const Measurement& measurement) {
    const Workload& w = measurement.workload;
    for (const VariantRun& variant_run : measurement.runs) {
      for (const StepSample& sample : variant_run.samples) {
        csv << w.section << "," << w.robots << "," << w.horizon << "," << w.targets << ","
            << sample.step << "," << variantName(variant_run.variant) << ","
            << (isExact(variant_run.variant) ? 1 : 0) << "," << plannerStatusName(sample.status)
            << ","
            << (sample.status == PlannerStatus::kInfeasible ? "none" : exactText(sample.score))
            << "," << fixedText(sample.milliseconds, 4) << "," << sample.nodes << "\n";
      }
    }
  };
  for (const Measurement& measurement : run.grid) rows(measurement);
  if (!run.splam.runs.empty()) rows(run.splam);
  return csv.str();
}

}  // namespace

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

  const std::vector<ReportTable> tables = benchTables(run);

  std::ostringstream markdown;
  markdown << "# igmpc bench\n\n"
           << "Command: `" << run.command << "`, from " << run.started << " to " << run.finished
           << ", " << std::thread::hardware_concurrency() << " hardware threads. "
           << "Every planner is given the same problem at every step of a closed-loop mission, "
           << "one after the other (the mission follows branch and bound's plan); times are the "
           << "wall clock of one planning call without a deadline; the naive rollouts and plain "
           << "trees run on the first " << run.grid_options.slow_steps << " of "
           << run.grid_options.steps << " steps, and only up to "
           << fixedText(run.grid_options.max_naive_sequences, 0) << " and "
           << fixedText(run.grid_options.max_tree_sequences, 0)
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
             << fixedText(summary.min_ratio, 4) << ", median " << fixedText(summary.median_ratio, 4)
             << ". Gain of log det of the predicted information over the root, short over long "
                "(what the tie-break gathers while min eig is flat): min "
             << fixedText(summary.min_gain_ratio, 4) << ", median "
             << fixedText(summary.median_gain_ratio, 4) << ".\n\n";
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

}  // namespace igmpc::bench
