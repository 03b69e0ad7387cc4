#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace igmpc::cli {

/// One trial of an experiment: its label values (one per label column, e.g. noise level,
/// strategy, horizon, trial index) identify it in results.csv.
struct TrialSpec {
  std::vector<std::string> labels;
};

/// A finished trial: label values plus one number per metric column.
struct TrialRow {
  std::vector<std::string> labels;
  std::vector<double> metrics;
};

/// Runs the trials of an experiment on `jobs` threads, appending one CSV row per finished trial
/// to results.csv as soon as it finishes (flushed), so an interrupted experiment resumes without
/// redoing finished trials: rows already in the file with the same labels are reused. Logs a
/// progress line (done/total, elapsed, ETA) after every trial.
class TrialRunner {
 public:
  using TrialFunction = std::function<std::vector<double>(const TrialSpec&)>;

  /// `settings` is everything the trials depend on besides their labels (the scenario's text,
  /// mission length, options); it is kept in settings.txt beside results.csv, and a directory
  /// whose trials were run with other settings is refused rather than mixed. Throws
  /// std::runtime_error if so, or if an existing results.csv has another header.
  TrialRunner(std::string csv_path, std::vector<std::string> label_columns,
              std::vector<std::string> metric_columns, const std::string& settings);

  /// Every trial's row, in the order of `trials`.
  std::vector<TrialRow> run(const std::vector<TrialSpec>& trials, const TrialFunction& function,
                            int jobs, const std::string& experiment_name);

 private:
  void checkSettings(const std::string& settings) const;
  void loadExisting();
  void appendRow(const TrialRow& row);

  std::string csv_path_;
  std::vector<std::string> label_columns_;
  std::vector<std::string> metric_columns_;
  std::map<std::vector<std::string>, TrialRow> done_;
};

}  // namespace igmpc::cli
