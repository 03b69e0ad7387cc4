// SPDX-License-Identifier: Apache-2.0
// The resumable trial runner an experiment's results.csv rests on: each trial's row is durable
// before it counts as done, a resumed run reuses rows and runs only the rest, and a folder of
// other settings, a second runner or a damaged row is handled without losing or mixing a row.
#include "igmpc/experiments/trial_runner.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fresh_directory.h"

namespace igmpc::experiments {
namespace {

std::vector<TrialSpec> trialsOf(int count) {
  std::vector<TrialSpec> trials;
  for (int t = 0; t < count; ++t) trials.push_back({{"mpc", std::to_string(t)}});
  return trials;
}

// A trial whose metrics are a function of its labels, counting its runs.
TrialRunner::TrialFunction counted(std::atomic<int>* runs) {
  return [runs](const TrialSpec& spec) {
    ++*runs;
    const double t = std::stod(spec.labels[1]);
    return std::vector<double>{t / 3.0, t * t};
  };
}

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

int lines(const std::string& text) {
  int count = 0;
  for (char c : text) count += c == '\n';
  return count;
}

TEST(TrialRunner, EveryTrialRunsOnceAndItsRowIsInTheFileWhenItIsToldDone) {
  const auto dir = test_support::freshDirectory("trial_runner_once");
  const std::string csv = (dir / "results.csv").string();
  std::atomic<int> runs{0};
  std::vector<int> told;
  TrialRunner runner(csv, {"strategy", "trial"}, {"info", "square"}, "settings A");
  const std::vector<TrialRow> rows =
      runner.run(trialsOf(6), counted(&runs), 2, "test", [&](int done, int total) {
        EXPECT_EQ(total, 6);
        // Durable before it is told: the file holds the header and `done` rows.
        EXPECT_EQ(lines(readText(csv)), 1 + done);
        told.push_back(done);
      });
  EXPECT_EQ(runs.load(), 6);
  ASSERT_EQ(rows.size(), 6u);
  for (int t = 0; t < 6; ++t) {
    EXPECT_EQ(rows[t].labels[1], std::to_string(t));  // in the order of the trials
    EXPECT_DOUBLE_EQ(rows[t].metrics[1], t * t);
  }
  EXPECT_EQ(told, (std::vector<int>{1, 2, 3, 4, 5, 6}));
}

TEST(TrialRunner, AResumedRunReusesTheRowsAndRunsOnlyTheRestWithTheSameNumbers) {
  const auto dir = test_support::freshDirectory("trial_runner_resume");
  const std::string csv = (dir / "results.csv").string();
  std::atomic<int> runs{0};
  std::vector<TrialRow> first;
  {
    TrialRunner runner(csv, {"strategy", "trial"}, {"info", "square"}, "settings A");
    first = runner.run(trialsOf(4), counted(&runs), 1, "test");
  }
  std::atomic<int> more{0};
  int first_told = -1;
  TrialRunner again(csv, {"strategy", "trial"}, {"info", "square"}, "settings A");
  const std::vector<TrialRow> rows =
      again.run(trialsOf(7), counted(&more), 2, "test", [&](int done, int) {
        if (first_told < 0) first_told = done;
      });
  EXPECT_EQ(more.load(), 3);
  EXPECT_EQ(first_told, 5);  // the 4 reused count as done
  ASSERT_EQ(rows.size(), 7u);
  for (int t = 0; t < 4; ++t) EXPECT_EQ(rows[t].metrics, first[t].metrics);  // bit for bit
  EXPECT_EQ(lines(readText(csv)), 1 + 7);
}

TEST(TrialRunner, AFolderOfOtherSettingsIsRefusedAndLeftAsItWas) {
  const auto dir = test_support::freshDirectory("trial_runner_settings");
  const std::string csv = (dir / "results.csv").string();
  std::atomic<int> runs{0};
  {
    TrialRunner runner(csv, {"strategy", "trial"}, {"info", "square"}, "settings A");
    runner.run(trialsOf(2), counted(&runs), 1, "test");
  }
  const std::string before = readText(csv);
  EXPECT_THROW(TrialRunner(csv, {"strategy", "trial"}, {"info", "square"}, "settings B"),
               std::runtime_error);
  EXPECT_EQ(readText(csv), before);
}

TEST(TrialRunner, ASecondRunnerOnTheFolderIsRefusedWhileTheFirstHoldsIt) {
  const auto dir = test_support::freshDirectory("trial_runner_lock");
  const std::string csv = (dir / "results.csv").string();
  const TrialRunner first(csv, {"strategy", "trial"}, {"info", "square"}, "settings A");
  EXPECT_THROW(TrialRunner(csv, {"strategy", "trial"}, {"info", "square"}, "settings A"),
               std::runtime_error);
}

TEST(TrialRunner, ACutLastRowIsSetAsideAndItsTrialRunsAgain) {
  const auto dir = test_support::freshDirectory("trial_runner_cut");
  const std::string csv = (dir / "results.csv").string();
  std::atomic<int> runs{0};
  {
    TrialRunner runner(csv, {"strategy", "trial"}, {"info", "square"}, "settings A");
    runner.run(trialsOf(3), counted(&runs), 1, "test");
  }
  std::string text = readText(csv);
  text.resize(text.size() - 4);  // the last row cut by a full disk or a kill
  std::ofstream(csv, std::ios::trunc) << text;
  std::atomic<int> more{0};
  TrialRunner again(csv, {"strategy", "trial"}, {"info", "square"}, "settings A");
  const std::vector<TrialRow> rows = again.run(trialsOf(3), counted(&more), 1, "test");
  EXPECT_EQ(more.load(), 1);
  EXPECT_DOUBLE_EQ(rows[2].metrics[1], 4.0);
  EXPECT_TRUE(std::filesystem::exists(csv + ".damaged"));
  EXPECT_EQ(lines(readText(csv)), 1 + 3);
}

TEST(TrialRunner, AFailingTrialStopsTheRunAndLeavesOnlyWholeRows) {
  const auto dir = test_support::freshDirectory("trial_runner_failure");
  const std::string csv = (dir / "results.csv").string();
  TrialRunner runner(csv, {"strategy", "trial"}, {"info", "square"}, "settings A");
  EXPECT_THROW(runner.run(
                   trialsOf(5),
                   [](const TrialSpec& spec) -> std::vector<double> {
                     if (spec.labels[1] == "2") throw std::runtime_error("trial 2 failed");
                     return {1.0, 2.0};
                   },
                   1, "test"),
               std::runtime_error);
  const std::string text = readText(csv);
  EXPECT_EQ(lines(text), 1 + 2) << text;  // trials 0 and 1, nothing of trial 2
}

}  // namespace
}  // namespace igmpc::experiments
