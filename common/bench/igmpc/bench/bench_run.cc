// SPDX-License-Identifier: Apache-2.0
#include "igmpc/bench/bench_run.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <string>
#include <utility>
#include <vector>

#include "igmpc/bench/workloads.h"
#include "igmpc/logging.h"

namespace igmpc::bench {
namespace {

std::string localTime() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  return text;
}

StepProgress stepLogger(const std::string& what) {
  return [what](int done, int steps) {
    if (done == steps || done % 5 == 0) log()->info("bench: {}: step {}/{}", what, done, steps);
  };
}

/// The grid, SPLAM and the anytime planner: planning time per step without a deadline.
void measurePlanningTimes(const BenchSettings& options, BenchRun* result) {
  BenchRun& run = *result;
  const SweepOptions& grid = run.grid_options;
  const int anytime_steps = options.steps > 0 ? options.steps : (options.quick ? 2 : 10);
  const int splam_warm_up = options.quick ? 400 : 2000;
  for (int robots : run.robots) {
    for (int horizon : run.horizons) {
      for (int targets : run.targets) {
        GeolocationMissionConfig config = geolocationTeam(options.scenarios, robots, targets);
        config.planner.horizon = horizon;
        const std::string what = "n = " + std::to_string(robots) +
                                 ", N = " + std::to_string(horizon) +
                                 ", m = " + std::to_string(targets);
        log()->info("bench: {}", what);
        run.grid.push_back(measureGeolocation(config, grid, stepLogger(what)));
      }
    }
  }
  {
    SplamMissionConfig config = paperSplam(options.scenarios);
    config.planner.horizon = run.splam_horizon;
    log()->info("bench: SPLAM, N = {} (warming up to {} steps with N = 3)", run.splam_horizon,
                splam_warm_up);
    run.splam = measureSplam(config, run.splam_horizon, splam_warm_up, grid, stepLogger("SPLAM"));
  }
  {
    GeolocationMissionConfig config =
        geolocationTeam(options.scenarios, run.anytime_robots, run.anytime_targets);
    config.planner.horizon = run.anytime_horizon;
    log()->info("bench: anytime, n = {}, m = {}, deadlines {} s and {} s", run.anytime_robots,
                run.anytime_targets, run.short_deadline, run.long_deadline);
    run.anytime = measureAnytime(config, run.short_deadline, run.long_deadline, anytime_steps,
                                 stepLogger("anytime"));
    const std::vector<double> deadlines =
        options.quick ? std::vector<double>{0.01, 0.03, 0.1, 0.3}
                      : std::vector<double>{0.003, 0.01, 0.03, 0.1, 0.3, 1.0, 3.0};
    log()->info("bench: anytime profile of the first step, {} deadlines", deadlines.size());
    run.anytime_profile = anytimeProfile(config, deadlines);
  }
}

/// Every planner under a deadline on generated teams, with and without refinement.
void measureDeadlineSection(const BenchSettings& options, GeolocationRefiner* refiner,
                            BenchRun* run) {
  // (n, m): the paper's team, the 3-UAV, 6-target mission whose exact steps took 1-11 s
  // (issue 18), and a team of six with 30 targets, too large for the joint tree.
  const std::vector<std::pair<int, int>> teams =
      options.quick ? std::vector<std::pair<int, int>>{{2, 3}, {3, 6}}
                    : std::vector<std::pair<int, int>>{{2, 3}, {3, 6}, {6, 30}};
  const std::vector<double> deadlines =
      options.quick ? std::vector<double>{0.05} : std::vector<double>{0.1, 0.5};
  const int steps = options.steps > 0 ? options.steps : (options.quick ? 3 : 20);
  for (const auto& [robots, targets] : teams) {
    GeolocationMissionConfig config = geolocationTeam(options.scenarios, robots, targets);
    for (TeamSearch search : {TeamSearch::kExact, TeamSearch::kCoordinateDescent}) {
      for (bool refine : {false, true}) {
        if (refine && refiner == nullptr) continue;
        for (double deadline : deadlines) {
          DeadlineCase configuration{robots, targets, search, refine, deadline};
          char what[128];
          std::snprintf(what, sizeof(what), "deadline %g s, n = %d, m = %d, %s%s", deadline, robots,
                        targets, teamSearchName(search).c_str(), refine ? " + ipopt" : "");
          log()->info("bench: {}", what);
          run->deadlines.push_back(
              measureDeadlines(config, configuration, refiner, steps, stepLogger(what)));
        }
      }
    }
  }
}

}  // namespace

BenchRun measureBench(const BenchSettings& settings, GeolocationRefiner* refiner) {
  BenchRun run;
  run.started = localTime();
  run.robots = {1, 2, 3};
  run.horizons = {1, 2, 3, 4, 5};
  run.targets = {3, 10, 20};
  // Full: every plain tree up to n = 3, N = 5 (14.3 million sequences), naive rollouts up to
  // 3^10. Quick (the test suite): small trees only and two steps, under a minute.
  SweepOptions& grid = run.grid_options;
  grid.steps = settings.quick ? 2 : 10;
  grid.slow_steps = settings.quick ? 1 : 4;
  grid.max_naive_sequences = settings.quick ? 6561.0 : 59049.0;
  grid.max_tree_sequences = settings.quick ? 59049.0 : 1.5e7;
  if (settings.steps > 0) {
    grid.steps = settings.steps;
    grid.slow_steps = std::min(grid.slow_steps, settings.steps);
  }
  run.short_deadline = settings.quick ? 0.25 : 1.0;
  run.long_deadline = settings.quick ? 2.0 : 30.0;

  if (!settings.deadlines_only) measurePlanningTimes(settings, &run);
  measureDeadlineSection(settings, refiner, &run);
  run.finished = localTime();
  return run;
}

}  // namespace igmpc::bench
