// SPDX-License-Identifier: Apache-2.0
#include "igmpc/experiments/paper_tables.h"

#include "igmpc/build_info/build_info.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numeric>
#include <stdexcept>

#include "igmpc/core/angles.h"
#include "igmpc/experiments/trial_runner.h"
#include "igmpc/logging.h"
#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/mission/splam_mission.h"
#include "igmpc/mission/truth_linearised_covariance.h"
#include "igmpc/models/unicycle_model.h"
#include "igmpc/report/experiment_report.h"
#include "igmpc/report/line_chart.h"
#include "igmpc/report/markdown_table.h"
#include "igmpc/report/path_figure.h"
#include "igmpc/report/text_escaping.h"
#include "igmpc/report/text_file.h"
#include "igmpc/scenario/input_file.h"
#include "igmpc/scenario/run_record_io.h"
#include "igmpc/scenario/scenario.h"
#include "igmpc/scenario/scenario_overrides.h"

namespace igmpc::experiments {
namespace {

/// The experiment's base scenario, with the planner overrides the experiment was given.
Scenario baseScenario(const ExperimentOptions& options) {
  ScenarioOverrides overrides;
  overrides.max_doublings = options.max_doublings;
  return applyOverrides(loadScenario(options.scenario), overrides);
}

/// A row of a paper table: a strategy and its horizon (0 = fixed control, 1 = greedy).
struct TableRow {
  Strategy strategy;
  int horizon;
  std::string refiner = "";  ///< The refiner of an MPC row's plans ("" = plain EETS).
  std::string label() const {
    if (strategy == Strategy::kFixed) return "0 (fixed ctrl)";
    if (strategy == Strategy::kGreedy) return "1 (greedy)";
    return std::to_string(horizon) + (refiner.empty() ? "" : " + " + refiner);
  }
  /// What a figure caption calls the row: "fixed control (N = 0)", "greedy (N = 1)",
  /// "MPC, N = 5" or "MPC, N = 5 + ipopt".
  std::string caption() const {
    if (strategy == Strategy::kFixed) return "fixed control (N = 0)";
    if (strategy == Strategy::kGreedy) return "greedy (N = 1)";
    return "MPC, N = " + std::to_string(horizon) + (refiner.empty() ? "" : " + " + refiner);
  }
  /// The strategy column of results.csv: "mpc", or "mpc+ipopt" for a refined row.
  std::string strategyLabel() const {
    return strategyName(strategy) + (refiner.empty() ? "" : "+" + refiner);
  }
};

/// Fixed, greedy, MPC at each horizon, then (with a refiner) MPC at each horizon refined.
std::vector<TableRow> variantsFor(const std::vector<int>& horizons,
                                  const std::string& refiner = "") {
  std::vector<TableRow> variants{{Strategy::kFixed, 0}, {Strategy::kGreedy, 1}};
  for (int horizon : horizons) variants.push_back({Strategy::kMpc, horizon});
  if (!refiner.empty()) {
    for (int horizon : horizons) variants.push_back({Strategy::kMpc, horizon, refiner});
  }
  return variants;
}

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof(text), pattern, value);
  return text;
}

double mean(const std::vector<double>& values) {
  return values.empty() ? std::nan("")
                        : std::accumulate(values.begin(), values.end(), 0.0) / values.size();
}

/// The standard error of the mean of `values`: sample standard deviation over sqrt(n); 0 for
/// fewer than two values.
double standardError(const std::vector<double>& values) {
  if (values.size() < 2) return 0.0;
  const double average = mean(values);
  double squares = 0.0;
  for (double value : values) squares += (value - average) * (value - average);
  return std::sqrt(squares / (values.size() - 1) / values.size());
}

/// "MEAN ± SE" in `pattern` (standardError); the mean alone for a single value.
std::string meanWithError(const std::vector<double>& values, const char* pattern) {
  if (values.size() < 2) return format(pattern, mean(values));
  return format(pattern, mean(values)) + " ± " + format(pattern, standardError(values));
}

/// The standard error of mean(a) / mean(b) to first order (the delta method), a and b taken as
/// independent: the error bars of a ratio chart. 0 when b is the same sample as a (greedy's
/// own ratio of 1).
double ratioError(const std::vector<double>& a, const std::vector<double>& b) {
  if (a == b) return 0.0;
  const double ratio = mean(a) / mean(b);
  const double relative_a = standardError(a) / mean(a), relative_b = standardError(b) / mean(b);
  return std::abs(ratio) * std::sqrt(relative_a * relative_a + relative_b * relative_b);
}

/// A table's ratio against the horizon, one series per column with error bars (ratioError),
/// the paper's values as markers alone, and the greedy line at 1: `ratio` names the ratio on the
/// axis ("R = Trc / Trc(greedy)"), `symbol` its letter.
LineChart ratioChart(const std::string& title, const std::string& symbol, const std::string& ratio,
                     std::vector<LineSeries> series) {
  LineChart chart;
  chart.title = title;
  chart.x_label = "horizon N (0 = fixed, 1 = greedy)";
  chart.y_label = ratio;
  chart.series = std::move(series);
  chart.reference_y = 1.0;
  chart.reference_label = symbol + " = 1";
  return chart;
}

/// Keeps the first `count` options of every robot (Nw of the tables).
template <typename Options>
void keepOptions(Options* options, std::size_t count, const std::string& what) {
  if (options->size() < count) {
    throw std::runtime_error(what + ": the scenario has " + std::to_string(options->size()) +
                             " options, the table needs " + std::to_string(count));
  }
  options->resize(count);
}

/// The files every experiment folder holds beside report.html, then its figures' SVG files and
/// the saved trial records `runs` (names without folder or extension).
std::vector<ReportLink> experimentFiles(const std::vector<std::string>& figures,
                                        const std::vector<std::string>& runs) {
  std::vector<ReportLink> files{{"results.csv", "results.csv"},
                                {"table.md", "table.md"},
                                {"settings.txt", "settings.txt"},
                                {"every trial's paths (trials.html)", "trials.html"}};
  for (const std::string& figure : figures) files.push_back({figure + ".svg", figure + ".svg"});
  for (const std::string& run : runs) files.push_back({run + ".json", "runs/" + run + ".json"});
  return files;
}

/// Index of `variant`'s rows; rows are labelled (..., strategy, horizon, trial).
std::string variantKey(const TableRow& variant) {
  return variant.strategyLabel() + "/" + std::to_string(variant.horizon);
}

void writeMarkdown(const std::string& path, const std::string& text) { writeTextFile(path, text); }

// The paper's numbers, for the side-by-side tables.
struct PaperTable2Row {
  double info50, ratio50, info500, ratio500;
};
const std::map<int, PaperTable2Row> kPaperTable2{
    {0, {0.0080, 0.84, 0.0212, 0.53}}, {1, {0.0095, 1.00, 0.0403, 1.00}},
    {2, {0.0179, 1.88, 0.0535, 1.33}}, {3, {0.0219, 2.31, 0.0561, 1.39}},
    {4, {0.0333, 3.51, 0.0584, 1.45}}, {5, {0.0405, 4.26, 0.0596, 1.48}}};
// Table 1: Trc and R per noise level (columns) for N = 0, 1, 3, 5, 7. The paper prints 0.106
// for N = 5 at the highest noise, evidently 0.0106 (R = 0.91).
const std::map<int, std::vector<std::pair<double, double>>> kPaperTable1{
    {0, {{0.0065, 1.14}, {0.0084, 1.17}, {0.0111, 1.22}, {0.0153, 1.31}}},
    {1, {{0.0057, 1.00}, {0.0072, 1.00}, {0.0091, 1.00}, {0.0117, 1.00}}},
    {3, {{0.0052, 0.92}, {0.0067, 0.93}, {0.0085, 0.94}, {0.0112, 0.96}}},
    {5, {{0.0047, 0.83}, {0.0061, 0.85}, {0.0080, 0.88}, {0.0106, 0.91}}},
    {7, {{0.0042, 0.73}, {0.0055, 0.77}, {0.0075, 0.83}, {0.0107, 0.92}}}};

/// The paper's columns for `level`, if it is one of the paper's four levels.
std::optional<std::size_t> paperColumn(const NoiseLevel& level) {
  const auto& levels = paperNoiseLevels();
  for (std::size_t column = 0; column < levels.size(); ++column) {
    if (noiseLevelName(levels[column]) == noiseLevelName(level)) return column;
  }
  return std::nullopt;
}

/// P(0)'s robot block for Table 1: the covariance of one step of process noise from an exactly
/// known start, F2 Sigma F2^T of eq. (11) at the initial pose [m^2, rad^2]. The paper leaves P(0)
/// open. With every feature seen at every step, the map converges to the uncertainty of the pose
/// it was first anchored to, so P(0) sets the floor of Trc: a fixed 1 cm / 0.5 deg made Trc
/// independent of the noise level, while this reading gives the paper's magnitude and its growth
/// with the noise (docs/results.md, Table 1).
Eigen::Matrix3d oneStepProcessCovariance(const SplamMissionConfig& config) {
  const UnicycleModel motion(config.control_noise);
  Eigen::Matrix<double, 3, 2> F2;
  motion.propagate(config.initial_pose, {config.velocity, 0.0}, config.step_seconds,
                   Eigen::Vector2d::Zero(), nullptr, &F2);
  return F2 * config.control_noise * F2.transpose();
}

/// What an experiment's trials depend on besides their labels, for TrialRunner's settings.txt:
/// the build (a row of another commit may be another planner's), the mission length, the
/// options that change a trial (`own_settings`: the experiment's own, one "name: value" line
/// each) and the scenario file's text.
std::string trialSettings(const ExperimentOptions& options, const std::string& experiment,
                          int steps, const std::string& own_settings = "") {
  const std::string text = readInputFile(options.scenario, kMaxScenarioBytes, "a scenario");
  const BuildInfo& build = buildInfo();
  return "igmpc: " + std::string(build.version) + ", commit " + std::string(build.commit) + ", " +
         std::string(build.tree) + " tree\nexperiment: " + experiment +
         "\nsteps: " + std::to_string(steps) + "\nmax_doublings: " +
         (options.max_doublings ? std::to_string(*options.max_doublings)
                                : std::string("the scenario's")) +
         "\n" + own_settings + "scenario text:\n" + text;
}

void saveTrialRecord(const ExperimentOptions& options, const std::string& name,
                     const MissionRecord& record) {
  std::filesystem::create_directories(options.out + "/runs");
  writeRunRecord(record, options.out + "/runs/" + name + ".json");
}

/// Where the top view of trial `name` (e.g. "mpc-N3-trial4") goes, relative to the
/// experiment's folder.
std::string trialFigurePath(const std::string& name) { return "trials/paths-" + name + ".svg"; }

/// Writes the top view of every trial as it finishes, before its row is durable. A figure is an
/// aid, the row the result: a figure that cannot be written (a full disk) is logged and left out
/// (trials.html says "not drawn"), and the trial counts; the row's own write then reports the
/// disk. writeTextFile is atomic, so no half figure is left.
void saveTrialFigure(const ExperimentOptions& options, const std::string& name,
                     const MissionRecord& record) {
  try {
    writeTextFile(options.out + "/" + trialFigurePath(name), pathFigureSvg(record));
  } catch (const std::runtime_error& error) {
    log()->warn("{}; trials.html will say it was not drawn", error.what());
  }
}

/// One row of trials.html: what the caption calls the variant and the name its trials' files
/// start with (their names end "-trial<t>").
struct TrialFigureRow {
  std::string caption;
  std::string name;
};

/// trials.html: one row per variant, one column per trial (its seed), each cell a link to that
/// trial's top view (saveTrialFigure), so the figures of every trial are reachable from
/// report.html, not only trial 0's.
void writeTrialIndex(const ExperimentOptions& options, const std::string& title,
                     const std::string& figure, const std::vector<TrialFigureRow>& rows) {
  ReportTable index;
  index.caption = "Flight paths of every trial (" + figure +
                  "): one row per variant, one column per trial and its seed; each link opens "
                  "that trial's top view (SVG)";
  index.header = {"variant"};
  for (int trial = 0; trial < options.trials; ++trial) {
    index.header.push_back("trial " + std::to_string(trial) + ", seed " +
                           std::to_string(options.base_seed + trial));
  }
  int missing = 0;
  for (const TrialFigureRow& row : rows) {
    std::vector<std::string> cells{row.caption}, links{""};
    for (int trial = 0; trial < options.trials; ++trial) {
      const std::string path = trialFigurePath(row.name + "-trial" + std::to_string(trial));
      const bool drawn = std::filesystem::exists(options.out + "/" + path);
      missing += drawn ? 0 : 1;
      cells.push_back(drawn ? "paths" : "not drawn");
      links.push_back(drawn ? path : "");
    }
    index.rows.push_back(std::move(cells));
    index.links.push_back(std::move(links));
  }
  const ReportParameters parameters{
      {"scenario", options.scenario},
      {"trials", std::to_string(options.trials) + " per variant, seeds " +
                     std::to_string(options.base_seed) + ".." +
                     std::to_string(options.base_seed + options.trials - 1)},
      {"figures not drawn",
       std::to_string(missing) +
           (missing == 0 ? std::string()
                         : " (trials reused from a results.csv written before trials/ existed)")}};
  writeTextFile(options.out + "/trials.html",
                experimentReportHtml(title + ": every trial's flight paths", parameters, {index},
                                     {}, {{"report.html", "report.html"}}));
}

}  // namespace

const std::vector<NoiseLevel>& paperNoiseLevels() {
  // The paper's "sigma^2 Turn noise 3 deg" is read as a turn-rate variance in (deg/s)^2.
  static const std::vector<NoiseLevel> levels{{0.03, 3.0}, {0.04, 4.0}, {0.05, 5.0}, {0.06, 6.0}};
  return levels;
}

NoiseLevel parseNoiseLevel(const std::string& text) {
  const std::string expected =
      "expected VELOCITY_VARIANCE/TURN_RATE_VARIANCE, two positive numbers in (m/s)^2 and "
      "(deg/s)^2, e.g. 0.03/3";
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) {
    throw std::invalid_argument("noise level '" + text + "': " + expected);
  }
  auto number = [&](const std::string& part) {
    std::size_t used = 0;
    double value = std::nan("");
    try {
      value = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size() || !std::isfinite(value) || value <= 0.0) {
      throw std::invalid_argument("noise level '" + text + "': '" + part + "' is not " +
                                  "a positive number; " + expected);
    }
    return value;
  };
  return {number(text.substr(0, slash)), number(text.substr(slash + 1))};
}

std::string noiseLevelName(const NoiseLevel& level) {
  return format("%g", level.velocity_variance) + "/" + format("%g", level.turn_variance_deg2);
}

void runTable2(const ExperimentOptions& options) {
  const Scenario scenario = baseScenario(options);
  const auto* base = std::get_if<GeolocationMissionConfig>(&scenario.mission);
  if (base == nullptr)
    throw std::runtime_error(options.scenario + ": table2 needs a geolocation scenario");
  std::vector<int> checkpoints = options.steps;
  std::sort(checkpoints.begin(), checkpoints.end());
  const int steps = checkpoints.back();
  const std::string refiner = options.refiner ? options.refiner->name : "";
  const std::vector<TableRow> variants = variantsFor(options.horizons, refiner);

  std::vector<std::string> metrics;
  for (int checkpoint : checkpoints) metrics.push_back("info_at_" + std::to_string(checkpoint));
  for (const char* name :
       {"constraint_violations", "horizon_doublings", "targets_observed", "mean_planning_ms",
        "max_planning_ms", "violations_avoidable", "violations_start_inside",
        "violations_estimate_jump", "area_violation_steps"}) {
    metrics.push_back(name);
  }
  TrialRunner runner(
      options.out + "/results.csv", {"strategy", "horizon", "trial", "seed"}, metrics,
      trialSettings(options, "table2", steps, refiner.empty() ? "" : "refiner: " + refiner + "\n"));
  std::vector<TrialSpec> trials;
  for (const TableRow& variant : variants) {
    for (int trial = 0; trial < options.trials; ++trial) {
      trials.push_back({{variant.strategyLabel(), std::to_string(variant.horizon),
                         std::to_string(trial), std::to_string(options.base_seed + trial)}});
    }
  }
  const auto rows = runner.run(
      trials,
      [&](const TrialSpec& spec) {
        GeolocationMissionConfig config = *base;
        const std::string& strategy = spec.labels[0];
        const bool refined = strategy.find('+') != std::string::npos;
        config.planner.strategy = parseStrategy(strategy.substr(0, strategy.find('+')));
        config.planner.horizon = std::max(1, std::stoi(spec.labels[1]));
        config.planner.refine = refined;
        config.steps = steps;
        config.seed = std::stoull(spec.labels[3]);
        for (GeolocationUavConfig& uav : config.uavs) {
          keepOptions(&uav.roll_options, 3, options.scenario);
        }
        const std::unique_ptr<GeolocationRefiner> plan_refiner =
            refined ? options.refiner->make() : nullptr;
        const MissionRecord record = runGeolocationMission(config, plan_refiner.get());
        const std::string name = spec.labels[0] + "-N" + spec.labels[1] + "-trial" + spec.labels[2];
        saveTrialFigure(options, name, record);
        if (spec.labels[2] == "0") saveTrialRecord(options, name, record);
        std::vector<double> values;
        for (int checkpoint : checkpoints) values.push_back(record.objective_values.at(checkpoint));
        int observed = 0;
        for (const TargetTrack& target : record.targets) {
          observed +=
              std::any_of(record.observations.begin(), record.observations.end(),
                          [&](const ObservationRecord& o) { return o.target == target.id; });
        }
        const auto& seconds = record.planning_seconds;
        values.push_back(record.constraint_violations);
        values.push_back(record.horizon_doublings);
        values.push_back(observed);
        values.push_back(1000.0 * mean(seconds));
        values.push_back(1000.0 * *std::max_element(seconds.begin(), seconds.end()));
        values.push_back(record.violations.avoidable);
        values.push_back(record.violations.start_inside);
        values.push_back(record.violations.estimate_jump);
        values.push_back(record.violations.area);
        return values;
      },
      options.jobs, "table2", options.progress);

  // Means per variant and checkpoint; Ratio = mean Info / mean Info(greedy), as in the paper.
  std::map<std::string, std::vector<std::vector<double>>> by_variant;
  for (const TrialRow& row : rows) {
    by_variant[row.labels[0] + "/" + row.labels[1]].push_back(row.metrics);
  }
  auto metricValues = [&](const TableRow& variant, std::size_t column) {
    std::vector<double> values;
    for (const auto& metric : by_variant[variantKey(variant)]) values.push_back(metric[column]);
    return values;
  };
  auto metricMean = [&](const TableRow& variant, std::size_t column) {
    return mean(metricValues(variant, column));
  };
  // Violations are counted, never averaged: a mean of 0.1 would print as 0.
  auto violationText = [&](const TableRow& variant) {
    const std::size_t column = checkpoints.size();  // constraint_violations
    const auto& metrics = by_variant[variantKey(variant)];
    double steps = 0.0, avoidable = 0.0, jumps = 0.0, start_inside = 0.0, area = 0.0;
    int trials_with_any = 0;
    for (const auto& metric : metrics) {
      steps += metric[column];
      avoidable += metric[column + 5];
      start_inside += metric[column + 6];
      jumps += metric[column + 7];
      area += metric[column + 8];
      trials_with_any += metric[column] > 0.0 ? 1 : 0;
    }
    std::string text = format("%.0f", steps) + " in " + std::to_string(trials_with_any) + " of " +
                       std::to_string(metrics.size()) + " trials";
    if (steps > 0.0) {
      text += " (UAV-steps: " + format("%.0f", avoidable) + " avoidable, " + format("%.0f", jumps) +
              " estimate jump, " + format("%.0f", start_inside) + " start inside, " +
              format("%.0f", area) + " area)";
    }
    return text;
  };
  const TableRow greedy{Strategy::kGreedy, 1};
  ReportTable table;
  table.caption = "Table 2: Info = min eig(I(T0)) averaged over " + std::to_string(options.trials) +
                  " trials (± the standard error of the mean); Ratio = Info / Info(greedy)";
  table.header = {"N",
                  "Loop",
                  "Nw",
                  "Info",
                  "Ratio",
                  "paper Info",
                  "paper Ratio",
                  "steps violating a constraint",
                  "mean plan [ms]"};
  std::vector<LineSeries> series;
  for (std::size_t c = 0; c < checkpoints.size(); ++c) {
    LineSeries line{"Loop " + std::to_string(checkpoints[c]), {}, true};
    // The refined rows' line starts at greedy's ratio of 1.
    LineSeries refined_line{line.name + " + " + refiner, {{1.0, 1.0}}, true, {0.0}};
    LineSeries paper_line{"paper, Loop " + std::to_string(checkpoints[c]), {}, true, {}, false};
    const std::vector<double> greedy_values = metricValues(greedy, c);
    const double greedy_info = mean(greedy_values);
    for (const TableRow& variant : variants) {
      const double info = metricMean(variant, c);
      const double ratio = info / greedy_info;
      std::string paper_info = "", paper_ratio = "";
      if (auto it = kPaperTable2.find(variant.horizon); it != kPaperTable2.end()) {
        if (checkpoints[c] == 50) {
          paper_info = format("%.4f", it->second.info50);
          paper_ratio = format("%.2f", it->second.ratio50);
          if (variant.refiner.empty())
            paper_line.points.emplace_back(variant.horizon, it->second.ratio50);
        } else if (checkpoints[c] == 500) {
          paper_info = format("%.4f", it->second.info500);
          paper_ratio = format("%.2f", it->second.ratio500);
          if (variant.refiner.empty())
            paper_line.points.emplace_back(variant.horizon, it->second.ratio500);
        }
      }
      table.rows.push_back({variant.label(), std::to_string(checkpoints[c]),
                            variant.strategy == Strategy::kFixed ? "NA" : "3",
                            meanWithError(metricValues(variant, c), "%.4f"), format("%.2f", ratio),
                            paper_info, paper_ratio, violationText(variant),
                            format("%.1f", metricMean(variant, checkpoints.size() + 3))});
      LineSeries& own = variant.refiner.empty() ? line : refined_line;
      own.points.emplace_back(variant.horizon, ratio);
      own.errors.push_back(ratioError(metricValues(variant, c), greedy_values));
    }
    series.push_back(line);
    if (!refiner.empty()) series.push_back(refined_line);
    if (!paper_line.points.empty()) series.push_back(paper_line);
  }
  // Section 4.2.1's check of the fixed path.
  const TableRow fixed{Strategy::kFixed, 0};
  const double fixed_observed = metricMean(fixed, checkpoints.size() + 2);
  std::string check =
      "Fixed path check (Section 4.2.1): steps violating a no-go zone or the "
      "boundary " +
      violationText(fixed) + ", mean targets observed " + format("%.1f", fixed_observed) + " of " +
      std::to_string(base->targets.size()) + ".";

  const std::string ratio_svg = lineChartSvg(
      ratioChart("Table 2: Ratio against N", "Ratio", "Ratio = Info / Info(greedy)", series));
  writeTextFile(options.out + "/ratio_vs_horizon.svg", ratio_svg);

  std::vector<ReportFigure> figures{
      {"Ratio = Info / Info(greedy) against the horizon N at each Loop, with ± its standard "
       "error and the paper's values",
       ratio_svg}};
  std::vector<std::string> figure_files{"ratio_vs_horizon"}, runs;
  for (const TableRow& variant : variants) {
    const std::string name =
        variant.strategyLabel() + "-N" + std::to_string(variant.horizon) + "-trial0";
    const std::string path = options.out + "/runs/" + name + ".json";
    if (!std::filesystem::exists(path)) continue;
    const std::string svg = pathFigureSvg(readRunRecord(path));
    writeTextFile(options.out + "/paths-" + name + ".svg", svg);
    figures.push_back({"Flight paths, " + variant.caption() + ", trial 0 (seed " +
                           std::to_string(options.base_seed) + ", Figure 3)",
                       svg});
    figure_files.push_back("paths-" + name);
    runs.push_back(name);
  }
  std::vector<TrialFigureRow> trial_rows;
  for (const TableRow& variant : variants) {
    trial_rows.push_back(
        {variant.caption(), variant.strategyLabel() + "-N" + std::to_string(variant.horizon)});
  }
  writeTrialIndex(options, "Table 2", "Figure 3", trial_rows);
  const std::string markdown = "# Table 2 (geolocation)\n\nScenario: `" + options.scenario +
                               "`, trials " + std::to_string(options.trials) + ", seeds " +
                               std::to_string(options.base_seed) + ".." +
                               std::to_string(options.base_seed + options.trials - 1) + "\n\n" +
                               markdownTable(table) + check + "\n";
  writeMarkdown(options.out + "/table.md", markdown);
  const ReportParameters parameters{{"scenario", options.scenario},
                                    {"trials", std::to_string(options.trials)},
                                    {"base seed", std::to_string(options.base_seed)},
                                    {"fixed path check", check}};
  writeTextFile(options.out + "/report.html",
                experimentReportHtml("Table 2: multi-robot geolocation", parameters, {table},
                                     figures, experimentFiles(figure_files, runs)));
  std::printf("%s", markdown.c_str());
  std::printf("\nreport: %s/report.html\n", report::escapeForTerminal(options.out).c_str());
}

void runTable1(const ExperimentOptions& options) {
  const Scenario scenario = baseScenario(options);
  const auto* base = std::get_if<SplamMissionConfig>(&scenario.mission);
  if (base == nullptr)
    throw std::runtime_error(options.scenario + ": table1 needs a SPLAM scenario");
  const int steps = options.steps.front();
  const std::vector<TableRow> variants = variantsFor(options.horizons);
  const bool one_step = options.initial_covariance == InitialCovariance::kOneStepProcessNoise;
  const std::string initial_covariance = one_step ? "one-step" : "scenario";
  TrialRunner runner(
      options.out + "/results.csv", {"noise_level", "strategy", "horizon", "trial", "seed"},
      {"trc", "constraint_violations", "horizon_doublings", "features_mapped", "mean_planning_ms",
       "max_planning_ms", "trc_truth_linearised"},
      trialSettings(options, "table1", steps,
                    "initial_covariance: " + initial_covariance + "\n" + "simulated_noise_scale: " +
                        format("%.17g", options.simulated_noise_scale) + "\n"));
  std::vector<TrialSpec> trials;
  const std::vector<NoiseLevel>& levels = options.noise_levels;
  if (levels.empty()) throw std::runtime_error("table1 needs at least one noise level");
  // A level's index in `levels`, from its results.csv label.
  std::map<std::string, std::size_t> level_index;
  for (std::size_t level = 0; level < levels.size(); ++level) {
    if (!level_index.emplace(noiseLevelName(levels[level]), level).second) {
      throw std::runtime_error("noise level " + noiseLevelName(levels[level]) + " is given twice");
    }
  }
  for (const NoiseLevel& level : levels) {
    for (const TableRow& variant : variants) {
      for (int trial = 0; trial < options.trials; ++trial) {
        trials.push_back({{noiseLevelName(level), strategyName(variant.strategy),
                           std::to_string(variant.horizon), std::to_string(trial),
                           std::to_string(options.base_seed + trial)}});
      }
    }
  }
  const auto rows = runner.run(
      trials,
      [&](const TrialSpec& spec) {
        SplamMissionConfig config = *base;
        const std::size_t level = level_index.at(spec.labels[0]);
        const NoiseLevel& noise = levels[level];
        config.control_noise = Eigen::Vector2d(noise.velocity_variance, noise.turn_variance_deg2 *
                                                                            degreesToRadians(1.0) *
                                                                            degreesToRadians(1.0))
                                   .asDiagonal();
        config.simulated_noise_scale = options.simulated_noise_scale;
        if (one_step) {
          config.initial_covariance = oneStepProcessCovariance(config);
        }
        config.planner.strategy = parseStrategy(spec.labels[1]);
        config.planner.horizon = std::max(1, std::stoi(spec.labels[2]));
        config.steps = steps;
        config.seed = std::stoull(spec.labels[4]);
        keepOptions(&config.turn_rate_options, 3, options.scenario);
        const MissionRecord record = runSplamMission(config);
        const std::string name = "noise" + std::to_string(level) + "-" + spec.labels[1] + "-N" +
                                 spec.labels[2] + "-trial" + spec.labels[3];
        saveTrialFigure(options, name, record);
        if (spec.labels[3] == "0") saveTrialRecord(options, name, record);
        int mapped = 0;
        for (const TargetTrack& target : record.targets) mapped += !target.final_matrix.empty();
        const auto& seconds = record.planning_seconds;
        return std::vector<double>{record.final_objective_value,
                                   static_cast<double>(record.constraint_violations),
                                   static_cast<double>(record.horizon_doublings),
                                   static_cast<double>(mapped),
                                   1000.0 * mean(seconds),
                                   1000.0 * *std::max_element(seconds.begin(), seconds.end()),
                                   truthLinearisedTrc(config, record)};
      },
      options.jobs, "table1", options.progress);

  std::map<std::string, std::vector<std::vector<double>>> cells;  // level/strategy/horizon
  for (const TrialRow& row : rows) {
    cells[row.labels[0] + "/" + row.labels[1] + "/" + row.labels[2]].push_back(row.metrics);
  }
  auto cellValues = [&](std::size_t level, const TableRow& variant, std::size_t column) {
    std::vector<double> values;
    for (const auto& metric : cells[noiseLevelName(levels[level]) + "/" + variantKey(variant)]) {
      values.push_back(metric[column]);
    }
    return values;
  };
  auto cellMean = [&](std::size_t level, const TableRow& variant, std::size_t column) {
    return mean(cellValues(level, variant, column));
  };
  const TableRow greedy{Strategy::kGreedy, 1};
  // One table per measure of the final covariance: column 0 is the EKF's own P (the paper's
  // Trc), column 6 the truth-linearised reference along the same paths.
  auto trcTable = [&](std::size_t column, const std::string& what,
                      std::vector<LineSeries>* series) {
    ReportTable table;
    table.caption = "Table 1: Trc = mean trace(P)/rows over " + std::to_string(options.trials) +
                    " trials (± the standard error of the mean) after " + std::to_string(steps) +
                    " steps, " + what + "; R = Trc / Trc(greedy); paper values in brackets";
    table.header = {"N"};
    for (const NoiseLevel& level : levels) {
      table.header.push_back("Trc " + noiseLevelName(level));
      table.header.push_back("R " + noiseLevelName(level));
    }
    table.header.push_back("violations");
    for (const NoiseLevel& level : levels) {
      series->push_back({"noise " + noiseLevelName(level), {}, true});
    }
    // The paper's R per level, as markers alone after the measured series.
    std::vector<LineSeries> paper_series;
    for (const NoiseLevel& level : levels) {
      paper_series.push_back({"paper, noise " + noiseLevelName(level), {}, true, {}, false});
    }
    for (const TableRow& variant : variants) {
      std::vector<std::string> row{variant.label()};
      // Counts, never a rounded mean: violating steps, and the trials that had any.
      double violating_steps = 0.0;
      int trials = 0, trials_with_any = 0;
      for (std::size_t level = 0; level < levels.size(); ++level) {
        for (const auto& metric :
             cells[noiseLevelName(levels[level]) + "/" + variantKey(variant)]) {
          violating_steps += metric[1];
          trials_with_any += metric[1] > 0.0 ? 1 : 0;
          ++trials;
        }
      }
      for (std::size_t level = 0; level < levels.size(); ++level) {
        const double trc = cellMean(level, variant, column);
        const double ratio = trc / cellMean(level, greedy, column);
        std::string paper_trc, paper_ratio;
        const auto paper = kPaperTable1.find(variant.horizon);
        const auto paper_column = paperColumn(levels[level]);
        if (paper != kPaperTable1.end() && paper_column) {
          paper_trc = " (" + format("%.4f", paper->second[*paper_column].first) + ")";
          paper_ratio = " (" + format("%.2f", paper->second[*paper_column].second) + ")";
          paper_series[level].points.emplace_back(variant.horizon,
                                                  paper->second[*paper_column].second);
        }
        row.push_back(meanWithError(cellValues(level, variant, column), "%.5f") + paper_trc);
        row.push_back(format("%.2f", ratio) + paper_ratio);
        (*series)[level].points.emplace_back(variant.horizon, ratio);
        (*series)[level].errors.push_back(
            ratioError(cellValues(level, variant, column), cellValues(level, greedy, column)));
      }
      row.push_back(format("%.0f", violating_steps) + " in " + std::to_string(trials_with_any) +
                    " of " + std::to_string(trials) + " trials");
      table.rows.push_back(row);
    }
    for (LineSeries& paper : paper_series) {
      if (!paper.points.empty()) series->push_back(std::move(paper));
    }
    return table;
  };
  std::vector<LineSeries> series;
  const ReportTable table = trcTable(0, "the EKF's P", &series);
  std::vector<LineSeries> reference_series;
  const ReportTable reference_table =
      trcTable(6, "P linearised at the true state along the same paths", &reference_series);
  LineChart chart = ratioChart("Table 1: R against N per process-noise level", "R",
                               "R = Trc / Trc(greedy)", series);
  const std::string ratio_svg = lineChartSvg(chart);
  writeTextFile(options.out + "/ratio_vs_horizon.svg", ratio_svg);
  chart.title = "Table 1: R against N, P linearised at the true state";
  chart.series = reference_series;
  const std::string reference_ratio_svg = lineChartSvg(chart);
  writeTextFile(options.out + "/ratio_vs_horizon_truth_linearised.svg", reference_ratio_svg);
  std::vector<ReportFigure> figures{
      {"R = Trc / Trc(greedy) against the horizon N per noise level (the EKF's P), with ± its "
       "standard error and the paper's values",
       ratio_svg},
      {"R against N per noise level (P linearised at the true state), with ± its standard error "
       "and the paper's values",
       reference_ratio_svg}};
  std::vector<std::string> figure_files{"ratio_vs_horizon", "ratio_vs_horizon_truth_linearised"},
      runs;
  for (const TableRow& variant : variants) {
    const std::string name = "noise0-" + strategyName(variant.strategy) + "-N" +
                             std::to_string(variant.horizon) + "-trial0";
    const std::string path = options.out + "/runs/" + name + ".json";
    if (!std::filesystem::exists(path)) continue;
    const std::string svg = pathFigureSvg(readRunRecord(path));
    writeTextFile(options.out + "/paths-" + name + ".svg", svg);
    figures.push_back({"Robot path, noise " + noiseLevelName(levels.front()) + ", " +
                           variant.caption() + ", trial 0 (seed " +
                           std::to_string(options.base_seed) + ", Figure 1)",
                       svg});
    figure_files.push_back("paths-" + name);
    runs.push_back(name);
  }
  std::vector<TrialFigureRow> trial_rows;
  for (std::size_t level = 0; level < levels.size(); ++level) {
    for (const TableRow& variant : variants) {
      trial_rows.push_back({"noise " + noiseLevelName(levels[level]) + ", " + variant.caption(),
                            "noise" + std::to_string(level) + "-" + strategyName(variant.strategy) +
                                "-N" + std::to_string(variant.horizon)});
    }
  }
  writeTrialIndex(options, "Table 1", "Figure 1", trial_rows);
  const std::string markdown = "# Table 1 (SPLAM)\n\nScenario: `" + options.scenario +
                               "`, trials " + std::to_string(options.trials) + ", steps " +
                               std::to_string(steps) + "\n\n" + markdownTable(table) + "\n" +
                               markdownTable(reference_table);
  writeMarkdown(options.out + "/table.md", markdown);
  const ReportParameters parameters{
      {"scenario", options.scenario},
      {"trials", std::to_string(options.trials)},
      {"steps", std::to_string(steps)},
      {"base seed", std::to_string(options.base_seed)},
      {"noise levels",
       "velocity variance (m/s)^2 / turn-rate "
       "variance (deg/s)^2"},
      {"initial pose covariance", one_step ? "one step of process noise from an exact start (F2 "
                                             "Sigma F2^T at the initial pose)"
                                           : "the scenario's initial_pose_stddev at every level"},
      {"simulated control noise",
       format("%g", options.simulated_noise_scale) + " x the level's (the filter's)"}};
  writeTextFile(
      options.out + "/report.html",
      experimentReportHtml("Table 1: SPLAM under increasing process noise", parameters,
                           {table, reference_table}, figures, experimentFiles(figure_files, runs)));
  std::printf("%s", markdown.c_str());
  std::printf("\nreport: %s/report.html\n", report::escapeForTerminal(options.out).c_str());
}

}  // namespace igmpc::experiments
