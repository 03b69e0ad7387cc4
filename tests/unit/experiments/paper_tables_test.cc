// SPDX-License-Identifier: Apache-2.0
// Table 2 as the paper computes it (EETS + SQP): with a refiner every MPC row is run twice, plain
// and refined, the refined rows are labelled apart in results.csv and the table, and each
// refined trial's planner calls the refiner; without one, results.csv is what it always was.
#include "igmpc/experiments/paper_tables.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "fresh_directory.h"

namespace igmpc::experiments {
namespace {

// Counts its calls and never improves on the seed (the caller keeps the EETS plan).
class CountingRefiner final : public GeolocationRefiner {
 public:
  explicit CountingRefiner(std::atomic<int>* calls) : calls_(calls) {}
  RefinementOutcome refine(const GeolocationPrediction&, const Plan<double>&,
                           const Deadline&) override {
    ++*calls_;
    return {};
  }

 private:
  std::atomic<int>* calls_;
};

std::string fileText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Rows of results.csv whose strategy column is `strategy`.
int rowsOf(const std::string& csv, const std::string& strategy) {
  int rows = 0;
  std::istringstream lines(csv);
  for (std::string line; std::getline(lines, line);) {
    rows += line.rfind(strategy + ",", 0) == 0 ? 1 : 0;
  }
  return rows;
}

ExperimentOptions smallTable2(const std::filesystem::path& out) {
  ExperimentOptions options;
  options.scenario = std::string(IGMPC_SOURCE_DIR) + "/scenarios/geolocation_paper.textproto";
  options.out = out.string();
  options.trials = 2;
  options.jobs = 1;
  options.horizons = {2};
  options.steps = {50};  // the paper gives Info at 50 steps
  return options;
}

TEST(Table2, ARefinerAddsEveryMpcRowRefinedAndIsCalledByItsTrials) {
  const std::filesystem::path out = test_support::freshDirectory("table2_refined");
  std::atomic<int> calls{0};
  ExperimentOptions options = smallTable2(out);
  options.refiner = ExperimentOptions::Refiner{
      "counting", [&calls] { return std::make_unique<CountingRefiner>(&calls); }};
  runTable2(options);

  const std::string csv = fileText(out / "results.csv");
  EXPECT_EQ(rowsOf(csv, "mpc"), 2) << csv;
  EXPECT_EQ(rowsOf(csv, "mpc+counting"), 2) << csv;
  EXPECT_EQ(rowsOf(csv, "greedy"), 2) << csv;
  // Two trials of 50 steps, nearly every step planned and refined once.
  EXPECT_GE(calls.load(), 2 * 50 / 2);
  EXPECT_NE(fileText(out / "settings.txt").find("\nrefiner: counting\n"), std::string::npos)
      << "the settings name the refiner, so a folder of plain rows is not mixed with these";
  const std::string table = fileText(out / "table.md");
  EXPECT_NE(table.find("| 2 + counting |"), std::string::npos) << table;
  EXPECT_TRUE(std::filesystem::exists(out / "runs" / "mpc+counting-N2-trial0.json"));
  const std::string report = fileText(out / "report.html");
  for (const char* link :
       {"href=\"results.csv\"", "href=\"table.md\"", "href=\"runs/mpc+counting-N2-trial0.json\"",
        "href=\"ratio_vs_horizon.svg\""}) {
    EXPECT_NE(report.find(link), std::string::npos) << link;
  }
  EXPECT_NE(report.find("Flight paths, MPC, N = 2 + counting, trial 0"), std::string::npos);
  // The ratio chart: error bars on the measured lines, the paper's values as markers.
  EXPECT_NE(report.find("class=\"error-bar\""), std::string::npos);
  EXPECT_NE(report.find(">paper, Loop 50<"), std::string::npos);
}

TEST(Table2, TheFiguresOfEveryTrialAreReachableFromTheReport) {
  const std::filesystem::path out = test_support::freshDirectory("table2_trials");
  const ExperimentOptions options = smallTable2(out);
  runTable2(options);
  EXPECT_NE(fileText(out / "report.html").find("href=\"trials.html\""), std::string::npos);
  const std::string index = fileText(out / "trials.html");
  EXPECT_NE(index.find("Flight paths of every trial (Figure 3)"), std::string::npos) << index;
  EXPECT_NE(index.find("trial 1, seed 2"), std::string::npos) << index;
  for (const char* variant : {"fixed-N0", "greedy-N1", "mpc-N2"}) {
    for (int trial = 0; trial < options.trials; ++trial) {
      const std::string path =
          "trials/paths-" + std::string(variant) + "-trial" + std::to_string(trial) + ".svg";
      EXPECT_NE(index.find("<a href=\"" + path + "\">paths</a>"), std::string::npos) << path;
      // Each trial's own top view: its seed in the subtitle.
      const std::string svg = fileText(out / path);
      EXPECT_EQ(svg.rfind("<svg ", 0), 0u) << path;
      EXPECT_NE(svg.find("seed " + std::to_string(options.base_seed + trial) + "<"),
                std::string::npos)
          << path;
    }
  }
  EXPECT_NE(index.find("MPC, N = 2"), std::string::npos);
  // A trial reused from results.csv whose figure is gone is said to be so, not linked.
  std::filesystem::remove(out / "trials" / "paths-mpc-N2-trial1.svg");
  runTable2(options);
  const std::string again = fileText(out / "trials.html");
  EXPECT_EQ(again.find("paths-mpc-N2-trial1.svg"), std::string::npos);
  EXPECT_NE(again.find("not drawn"), std::string::npos);
}

TEST(Table2, WithoutARefinerNoRowIsRefinedAndTheSettingsSayNothingOfOne) {
  const std::filesystem::path out = test_support::freshDirectory("table2_plain");
  runTable2(smallTable2(out));
  const std::string csv = fileText(out / "results.csv");
  EXPECT_EQ(rowsOf(csv, "mpc"), 2) << csv;
  EXPECT_EQ(csv.find('+'), std::string::npos) << csv;
  EXPECT_EQ(fileText(out / "settings.txt").find("\nrefiner:"), std::string::npos);
}

}  // namespace
}  // namespace igmpc::experiments
