// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace igmpc::experiments {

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
/// to results.csv as soon as it finishes, so an interrupted experiment resumes without redoing
/// finished trials: rows already in the file with the same labels are reused. A trial counts as
/// done (and is told to the progress callback) only once its row is on disk (written whole and
/// fsync'ed). Holds an exclusive lock on experiment.lock in the directory
/// while it exists, so that two experiments never write into one directory at once.
class TrialRunner {
 public:
  using TrialFunction = std::function<std::vector<double>(const TrialSpec&)>;

  /// `settings` is everything the trials depend on besides their labels (the scenario's text,
  /// mission length, options); it is kept in settings.txt beside results.csv, and a directory
  /// whose trials were run with other settings is refused rather than mixed. A last row cut
  /// short (an interrupted write) is moved to results.csv.damaged and its trial runs again.
  /// Throws std::runtime_error, with nothing in the directory changed, if another experiment
  /// holds the lock, the settings differ, results.csv has another header, a damaged row that
  /// is not the last, or one trial twice, or the directory cannot be written.
  TrialRunner(std::string csv_path, std::vector<std::string> label_columns,
              std::vector<std::string> metric_columns, const std::string& settings);
  ~TrialRunner();
  TrialRunner(const TrialRunner&) = delete;
  TrialRunner& operator=(const TrialRunner&) = delete;

  /// Told (done, total) each time a trial's row is durable; done counts the reused rows too.
  using Progress = std::function<void(int done, int total)>;

  /// Every trial's row, in the order of `trials`. Throws the first failure (of a trial, or of
  /// writing a row: then the row is not in the file and no later trial starts). `progress`
  /// (may be empty) is called under the runner's lock, once per trial done.
  std::vector<TrialRow> run(const std::vector<TrialSpec>& trials, const TrialFunction& function,
                            int jobs, const std::string& experiment_name,
                            const Progress& progress = {});

 private:
  void lockDirectory();
  void checkSettings(const std::string& settings) const;
  void loadExisting();
  void setAsideDamagedLastRow(const std::string& text, std::size_t offset, int line_number,
                              const std::string& problem);
  void appendRow(const TrialRow& row);

  std::string csv_path_;
  std::vector<std::string> label_columns_;
  std::vector<std::string> metric_columns_;
  std::map<std::vector<std::string>, TrialRow> done_;
  int lock_descriptor_ = -1;
  int csv_descriptor_ = -1;
};

}  // namespace igmpc::experiments
