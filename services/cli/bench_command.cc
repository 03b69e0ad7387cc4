// SPDX-License-Identifier: Apache-2.0
// `igmpc bench [--out DIR] [--quick] [--deadlines-only]`: planning time per step and nodes
// expanded of every planner variant against robots n, horizon N and targets m, SPLAM, the anytime
// planner for a large team, and how late every planner answers under a deadline, all in one run
// (docs/performance.md). Prints the tables, writes CSV, Markdown, SVG plots and report.html;
// exits 1 if the exact planners ever disagree.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "bench_report.h"
#include "deadline_sweep.h"
#include "igmpc/logging.h"
#include "igmpc/scenario/scenario.h"
#include "igmpc/scenario/shipped_files.h"
#include "planning_sweep.h"
#include "subcommand_registry.h"
#include "workloads.h"

#if defined(IGMPC_HAVE_IPOPT_REFINER)
#include "igmpc/refine/ipopt_geolocation_refiner.h"
#endif

namespace igmpc::cli {
namespace {

struct BenchOptions {
  std::string out = "runs/bench";
  std::string scenarios = "scenarios";
  bool quick = false;
  bool deadlines_only = false;
  int steps = 0;  ///< 0: the mode's default.
};

std::string localTime() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  return text;
}

bench::StepProgress stepLogger(const std::string& what) {
  return [what](int done, int steps) {
    if (done == steps || done % 5 == 0) log()->info("bench: {}: step {}/{}", what, done, steps);
  };
}

/// The grid, SPLAM and the anytime planner: planning time per step without a deadline.
void measurePlanningTimes(const BenchOptions& options, BenchRun* result) {
  BenchRun& run = *result;
  const bench::SweepOptions& grid = run.grid_options;
  const int anytime_steps = options.steps > 0 ? options.steps : (options.quick ? 2 : 10);
  const int splam_warm_up = options.quick ? 400 : 2000;
  for (int robots : run.robots) {
    for (int horizon : run.horizons) {
      for (int targets : run.targets) {
        GeolocationMissionConfig config =
            bench::geolocationTeam(options.scenarios, robots, targets);
        config.planner.horizon = horizon;
        const std::string what = "n = " + std::to_string(robots) +
                                 ", N = " + std::to_string(horizon) +
                                 ", m = " + std::to_string(targets);
        log()->info("bench: {}", what);
        run.grid.push_back(bench::measureGeolocation(config, grid, stepLogger(what)));
      }
    }
  }
  {
    SplamMissionConfig config = bench::paperSplam(options.scenarios);
    config.planner.horizon = run.splam_horizon;
    log()->info("bench: SPLAM, N = {} (warming up to {} steps with N = 3)", run.splam_horizon,
                splam_warm_up);
    run.splam =
        bench::measureSplam(config, run.splam_horizon, splam_warm_up, grid, stepLogger("SPLAM"));
  }
  {
    GeolocationMissionConfig config =
        bench::geolocationTeam(options.scenarios, run.anytime_robots, run.anytime_targets);
    config.planner.horizon = run.anytime_horizon;
    log()->info("bench: anytime, n = {}, m = {}, deadlines {} s and {} s", run.anytime_robots,
                run.anytime_targets, run.short_deadline, run.long_deadline);
    run.anytime = bench::measureAnytime(config, run.short_deadline, run.long_deadline,
                                        anytime_steps, stepLogger("anytime"));
    const std::vector<double> deadlines =
        options.quick ? std::vector<double>{0.01, 0.03, 0.1, 0.3}
                      : std::vector<double>{0.003, 0.01, 0.03, 0.1, 0.3, 1.0, 3.0};
    log()->info("bench: anytime profile of the first step, {} deadlines", deadlines.size());
    run.anytime_profile = bench::anytimeProfile(config, deadlines);
  }
}

/// Every planner under a deadline on generated teams, with and without Ipopt refinement.
void measureDeadlineSection(const BenchOptions& options, BenchRun* run) {
  // (n, m): the paper's team, the 3-UAV, 6-target mission whose exact steps took 1-11 s
  // (issue 18), and a team of six with 30 targets, too large for the joint tree.
  const std::vector<std::pair<int, int>> teams =
      options.quick ? std::vector<std::pair<int, int>>{{2, 3}, {3, 6}}
                    : std::vector<std::pair<int, int>>{{2, 3}, {3, 6}, {6, 30}};
  const std::vector<double> deadlines =
      options.quick ? std::vector<double>{0.05} : std::vector<double>{0.1, 0.5};
  const int steps = options.steps > 0 ? options.steps : (options.quick ? 3 : 20);
#if defined(IGMPC_HAVE_IPOPT_REFINER)
  IpoptGeolocationRefiner ipopt;
  GeolocationRefiner* refiner = &ipopt;
#else
  GeolocationRefiner* refiner = nullptr;
  log()->warn("bench: built without the Ipopt refiner: deadlines measured without refinement");
#endif
  for (const auto& [robots, targets] : teams) {
    GeolocationMissionConfig config = bench::geolocationTeam(options.scenarios, robots, targets);
    for (TeamSearch search : {TeamSearch::kExact, TeamSearch::kCoordinateDescent}) {
      for (bool refine : {false, true}) {
        if (refine && refiner == nullptr) continue;
        for (double deadline : deadlines) {
          bench::DeadlineCase configuration{robots, targets, search, refine, deadline};
          char what[128];
          std::snprintf(what, sizeof(what), "deadline %g s, n = %d, m = %d, %s%s", deadline, robots,
                        targets, teamSearchName(search).c_str(), refine ? " + ipopt" : "");
          log()->info("bench: {}", what);
          run->deadlines.push_back(
              bench::measureDeadlines(config, configuration, refiner, steps, stepLogger(what)));
        }
      }
    }
  }
}

void runBench(const BenchOptions& options, const std::string& command) {
  BenchRun run;
  run.command = command;
  run.started = localTime();
  run.robots = {1, 2, 3};
  run.horizons = {1, 2, 3, 4, 5};
  run.targets = {3, 10, 20};
  // Full: every plain tree up to n = 3, N = 5 (14.3 million sequences), naive rollouts up to
  // 3^10. Quick (the test suite): small trees only and two steps, under a minute.
  bench::SweepOptions& grid = run.grid_options;
  grid.steps = options.quick ? 2 : 10;
  grid.slow_steps = options.quick ? 1 : 4;
  grid.max_naive_sequences = options.quick ? 6561.0 : 59049.0;
  grid.max_tree_sequences = options.quick ? 59049.0 : 1.5e7;
  if (options.steps > 0) {
    grid.steps = options.steps;
    grid.slow_steps = std::min(grid.slow_steps, options.steps);
  }
  run.short_deadline = options.quick ? 0.25 : 1.0;
  run.long_deadline = options.quick ? 2.0 : 30.0;

  const auto start = std::chrono::steady_clock::now();
  if (!options.deadlines_only) measurePlanningTimes(options, &run);
  measureDeadlineSection(options, &run);
  run.finished = localTime();
  const std::string markdown = writeBenchReport(run, options.out);
  std::printf("%s\nfiles: %s/bench.csv, bench.md, plans.csv, *.svg, report.html\n",
              markdown.c_str(), options.out.c_str());
  log()->info("bench: done in {:.1f} s",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  if (const int mismatches = exactMismatches(run); mismatches > 0) {
    throw CommandFailure(1, "igmpc bench: " + std::to_string(mismatches) +
                                " plans of exact planners differ from branch and bound's");
  }
}

void addBenchCommand(CLI::App& app) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* command = app.add_subcommand(
      "bench",
      "Planning time per step and nodes expanded of every planner, side by side: table, CSV, "
      "SVG plots and report.html");
  command->add_option("--out", options->out, "Output directory")->capture_default_str();
  command->add_flag("--quick", options->quick,
                    "Small trees and two steps per workload (under a minute, for the tests)");
  command->add_flag("--deadlines-only", options->deadlines_only,
                    "Only the deadline measurement (every planner under a deadline, with and "
                    "without Ipopt)");
  command->add_option("--scenarios", options->scenarios, "Directory of the shipped scenarios")
      ->capture_default_str();
  command->add_option("--steps", options->steps, "Mission steps per workload (default 10, quick 2)")
      ->check(CLI::Range(1, 100000));
  command->callback([options]() {
    std::string line = "igmpc bench --out " + options->out;
    if (options->quick) line += " --quick";
    if (options->deadlines_only) line += " --deadlines-only";
    if (options->steps > 0) line += " --steps " + std::to_string(options->steps);
    if (options->scenarios != "scenarios") line += " --scenarios " + options->scenarios;
    // The default "scenarios" is the shipped folder when there is none here.
    options->scenarios = resolveShippedPath(options->scenarios);
    try {
      runBench(*options, line);
    } catch (const CommandFailure&) {
      throw;
    } catch (const ScenarioError& error) {
      throw CommandFailure(2, error.what());
    } catch (const std::exception& error) {
      throw CommandFailure(1, std::string("igmpc bench: ") + error.what());
    }
  });
}

const SubcommandRegistration kBenchRegistration("bench", addBenchCommand);

}  // namespace
}  // namespace igmpc::cli
