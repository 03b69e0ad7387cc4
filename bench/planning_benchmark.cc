// SPDX-License-Identifier: Apache-2.0
// Planning time per step, measured on closed-loop missions with every planner variant run on the
// same problem at every step (interleaved, so the ratios hold on a busy machine), and checked to
// return the same plan. Prints a Markdown table per workload; --out also writes it to a file.
//
//   build/bin/igmpc_planning_benchmark [--workload paper|larger|splam|threads|all]
//                                      [--steps N] [--slow-steps K] [--repetitions R]
//                                      [--out FILE]

#include <time.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "igmpc/bench/sample_statistics.h"
#include "igmpc/bench/workloads.h"
#include "igmpc/planning/exhaustive_tree_search.h"
#include "igmpc/report/text_file.h"

#ifndef IGMPC_SCENARIO_DIRECTORY
#define IGMPC_SCENARIO_DIRECTORY "scenarios"
#endif

namespace igmpc::bench {
namespace {

struct Variant {
  std::string name;
  bool naive = false;
  TreeSearchOptions options;
  int max_steps = 1 << 30;  ///< Slow variants run only on the first steps.
};

/// CPU time of the whole process (all threads) [ms].
double processCpuMilliseconds() {
  timespec time{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &time);
  return 1e3 * static_cast<double>(time.tv_sec) + 1e-6 * static_cast<double>(time.tv_nsec);
}

/// The 1-minute load average: how busy the machine was (other processes share the cores).
std::string loadAverage() {
  std::ifstream file("/proc/loadavg");
  std::string first;
  file >> first;
  return first.empty() ? "unknown" : first;
}

struct Measurement {
  std::vector<double> milliseconds;      ///< Wall-clock per step run; NaN where skipped.
  std::vector<double> cpu_milliseconds;  ///< Process CPU time (all threads) per step run.
  std::vector<double> nodes;
  int mismatches = 0;
};

/// Median over the steps both ran of baseline time / variant time.
double medianRatio(const std::vector<double>& baseline, const std::vector<double>& variant) {
  std::vector<double> ratios;
  for (std::size_t k = 0; k < variant.size(); ++k) {
    const double a = baseline[k], b = variant[k];
    if (!std::isnan(a) && !std::isnan(b) && b > 0.0) ratios.push_back(a / b);
  }
  return median(ratios);
}

std::string fixed(double value, int digits) {
  if (std::isnan(value)) return "-";
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

template <typename Control>
bool samePlan(const Plan<Control>& a, const Plan<Control>& b) {
  if (a.status != b.status) return false;
  if (a.status == PlannerStatus::kInfeasible) return true;  // the naive baseline keeps no prefix
  return a.controls == b.controls && a.score == b.score && a.doublings == b.doublings;
}

/// Runs every variant on every step of the workload and returns the table.
template <typename Workload>
std::string measure(const std::string& title, Workload workload,
                    const std::vector<Variant>& variants, int steps, int baseline,
                    const std::string& notes) {
  std::vector<Measurement> results(variants.size());
  int timeouts = 0;
  const std::string load_before = loadAverage();
  for (int k = 0; k < steps; ++k) {
    const auto problem = workload.problem();
    using Problem = std::decay_t<decltype(problem)>;
    std::optional<Plan<typename Problem::Control>> reference;
    Plan<typename Problem::Control> chosen;
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const Variant& variant = variants[v];
      if (k >= variant.max_steps) {
        results[v].milliseconds.push_back(std::nan(""));
        results[v].cpu_milliseconds.push_back(std::nan(""));
        results[v].nodes.push_back(std::nan(""));
        continue;
      }
      const auto start = Clock::now();
      const double cpu_start = processCpuMilliseconds();
      const Plan<typename Problem::Control> plan =
          variant.naive
              ? naiveRollouts(problem, variant.options.decisions, variant.options.max_doublings)
              : ExhaustiveTreeSearch<Problem>(variant.options).solve(problem, Deadline::never());
      const double milliseconds =
          std::chrono::duration<double, std::milli>(Clock::now() - start).count();
      results[v].milliseconds.push_back(milliseconds);
      results[v].cpu_milliseconds.push_back(processCpuMilliseconds() - cpu_start);
      results[v].nodes.push_back(static_cast<double>(plan.nodes_expanded));
      timeouts += plan.status == PlannerStatus::kTimeout ? 1 : 0;
      if (!reference) {
        reference = plan;
      } else if (!samePlan(*reference, plan)) {
        ++results[v].mismatches;
      }
      if (!variant.naive && variant.options.branch_and_bound && variant.options.threads == 1) {
        chosen = plan;
      }
    }
    workload.advance(chosen.empty() ? *reference : chosen);
    std::cerr << title << ": step " << k + 1 << "/" << steps << "\r" << std::flush;
  }
  std::cerr << "\n";
  std::ostringstream table;
  table << "### " << title << "\n\n"
        << notes << " Load average " << load_before << " before, " << loadAverage()
        << " after.\n\n";
  table << "| planner | steps | median ms | p90 ms | max ms | median CPU ms | median nodes "
        << "| speed-up vs " << variants[baseline].name << " (wall, CPU) | plans differing |\n";
  table << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const Measurement& m = results[v];
    const int ran = static_cast<int>(std::count_if(m.milliseconds.begin(), m.milliseconds.end(),
                                                   [](double t) { return !std::isnan(t); }));
    table << "| " << variants[v].name << " | " << ran << " | " << fixed(median(m.milliseconds), 3)
          << " | " << fixed(quantile(m.milliseconds, 0.9), 3) << " | "
          << fixed(quantile(m.milliseconds, 1.0), 3) << " | "
          << fixed(median(m.cpu_milliseconds), 3) << " | " << fixed(median(m.nodes), 0) << " | "
          << fixed(medianRatio(results[baseline].milliseconds, m.milliseconds), 1) << ", "
          << fixed(medianRatio(results[baseline].cpu_milliseconds, m.cpu_milliseconds), 1) << " | "
          << m.mismatches << " |\n";
  }
  if (timeouts > 0) table << "\n" << timeouts << " searches timed out.\n";
  table << "\n";
  return table.str();
}

/// One row of the thread table: the same search alternately on 1 and 2 threads.
template <typename Problem>
std::string threadScaling(const std::string& name, const Problem& problem,
                          TreeSearchOptions options, int repetitions) {
  std::vector<double> wall[2], cpu[2];
  std::int64_t nodes = 0;
  Plan<typename Problem::Control> plans[2];
  for (int r = 0; r < repetitions; ++r) {
    for (int t = 0; t < 2; ++t) {
      options.threads = t + 1;
      const auto start = Clock::now();
      const double cpu_start = processCpuMilliseconds();
      plans[t] = ExhaustiveTreeSearch<Problem>(options).solve(problem, Deadline::never());
      wall[t].push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
      cpu[t].push_back(processCpuMilliseconds() - cpu_start);
      nodes = plans[t].nodes_expanded;
    }
    if (!samePlan(plans[0], plans[1])) throw std::runtime_error(name + ": plans differ");
  }
  const double min1 = quantile(wall[0], 0.0), min2 = quantile(wall[1], 0.0);
  std::ostringstream row;
  row << "| " << name << " | " << nodes << " | " << fixed(min1, 2) << " | " << fixed(min2, 2)
      << " | " << fixed(min1 / min2, 2) << " | " << fixed(median(wall[0]), 2) << " | "
      << fixed(median(wall[1]), 2) << " | " << fixed(median(wall[0]) / median(wall[1]), 2) << " | "
      << fixed(median(cpu[0]), 1) << ", " << fixed(median(cpu[1]), 1) << " |\n";
  return row.str();
}

std::vector<Variant> geolocationVariants(int horizon, int max_doublings, int slow_steps,
                                         bool with_naive) {
  TreeSearchOptions base;
  base.decisions = horizon;
  base.max_doublings = max_doublings;
  auto with = [&](bool branch_and_bound, bool tables, int threads) {
    TreeSearchOptions options = base;
    options.branch_and_bound = branch_and_bound;
    options.search_tables = tables;
    options.threads = threads;
    return options;
  };
  std::vector<Variant> variants;
  if (with_naive) variants.push_back({"naive rollouts", true, base, slow_steps});
  variants.push_back({"tree, node by node", false, with(false, false, 1), slow_steps});
  variants.push_back({"tree, node by node, 2 threads", false, with(false, false, 2), slow_steps});
  variants.push_back({"tree, tables", false, with(false, true, 1), slow_steps});
  variants.push_back({"tree, tables, 2 threads", false, with(false, true, 2), slow_steps});
  variants.push_back({"branch and bound", false, with(true, true, 1)});
  variants.push_back({"branch and bound, 2 threads", false, with(true, true, 2)});
  return variants;
}

}  // namespace
}  // namespace igmpc::bench

int main(int argc, char** argv) {
  using namespace igmpc;
  using namespace igmpc::bench;
  CLI::App app{"Planning time per step of every planner variant, side by side"};
  std::string workload = "all";
  std::string scenarios = IGMPC_SCENARIO_DIRECTORY;
  std::string out;
  int steps = 50;
  int slow_steps = 20;
  int splam_horizon = 7;
  int repetitions = 9;
  app.add_option("--workload", workload, "paper, larger, splam, threads or all")
      ->check(CLI::IsMember({"paper", "larger", "splam", "threads", "all"}));
  app.add_option("--repetitions", repetitions, "Runs per thread count in the threads workload")
      ->check(CLI::Range(1, 1000));
  app.add_option("--scenarios", scenarios, "Directory of the shipped scenario files");
  app.add_option("--steps", steps, "Mission steps per workload")->check(CLI::Range(1, 100000));
  app.add_option("--slow-steps", slow_steps,
                 "Steps on which the slow planners (naive, plain tree) also run")
      ->check(CLI::Range(0, 100000));
  app.add_option("--splam-horizon", splam_horizon, "N of the SPLAM workload")
      ->check(CLI::Range(1, 12));
  app.add_option("--out", out, "Also write the tables to this Markdown file");
  CLI11_PARSE(app, argc, argv);

  std::ostringstream report;
  report << "Machine: " << std::thread::hardware_concurrency() << " hardware threads. Times are "
         << "wall-clock per planning call, Deadline::never(), no refinement.\n\n";
  try {
    if (workload == "paper" || workload == "all") {
      const GeolocationMissionConfig config = paperGeolocation(scenarios);
      report << measure("Paper geolocation (n = 2, m = 3, N = 5, Nw = 3)",
                        GeolocationWorkload(config),
                        geolocationVariants(config.planner.horizon, config.planner.max_doublings,
                                            slow_steps, true),
                        steps, 0,
                        "scenarios/geolocation_paper.textproto, min eig objective, up to 3 "
                        "horizon doublings; the mission follows the branch-and-bound plan.");
    }
    if (workload == "larger" || workload == "all") {
      const GeolocationMissionConfig config = largerGeolocation(scenarios);
      report << measure("Geolocation n = 3, m = 10, N = 5, Nw = 3", GeolocationWorkload(config),
                        geolocationVariants(config.planner.horizon, config.planner.max_doublings,
                                            std::min(slow_steps, 3), false),
                        steps, 0,
                        "The paper's mission with a third UAV and seven more targets "
                        "(bench/workloads.cc); 27^5 = 14.3 million sequences.");
    }
    if (workload == "splam" || workload == "all") {
      SplamMissionConfig config = paperSplam(scenarios);
      config.planner.horizon = splam_horizon;
      TreeSearchOptions options;
      options.decisions = splam_horizon;
      options.max_doublings = config.planner.max_doublings;
      TreeSearchOptions two = options;
      two.threads = 2;
      const std::vector<Variant> variants = {{"naive rollouts", true, options, slow_steps},
                                             {"tree", false, options},
                                             {"tree, 2 threads", false, two}};
      SplamWorkload splam(config);
      const int features = static_cast<int>(config.features.size());
      splam.warmUp(features, 3, 2000);
      const std::string title = "SPLAM (" + std::to_string(splam.mappedFeatures()) +
                                " mapped features, N = " + std::to_string(splam_horizon) +
                                ", Nw = 3)";
      const std::string notes =
          "scenarios/splam_paper.textproto with N = " + std::to_string(splam_horizon) +
          ", trace(P)/rows objective; the mission first runs " + std::to_string(splam.step()) +
          " steps with N = 3 to map the features (" + std::to_string(splam.mappedFeatures()) +
          " of " + std::to_string(features) + " mapped).";
      report << measure(title, std::move(splam), variants, steps, 0, notes);
    }
    if (workload == "threads" || workload == "all") {
      report << "### Two threads against one\n\n"
             << "The same search " << repetitions << " times with 1 and 2 threads alternately; "
             << "the minimum is the run least disturbed by other processes. Load average "
             << loadAverage() << ".\n\n"
             << "| search | nodes | 1 thread min ms | 2 threads min ms | speed-up (min) | "
             << "1 thread median ms | 2 threads median ms | speed-up (median) | CPU ms 1, 2 |\n"
             << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
      TreeSearchOptions plain;
      plain.branch_and_bound = false;
      TreeSearchOptions longer = plain;
      longer.decisions = 6;
      TreeSearchOptions node_by_node = plain;
      node_by_node.search_tables = false;
      const GeolocationMissionConfig paper = paperGeolocation(scenarios);
      const GeolocationMissionConfig larger = largerGeolocation(scenarios);
      report << threadScaling("paper geolocation step 0, tree with tables",
                              GeolocationWorkload(paper).problem(), plain, repetitions)
             << threadScaling("paper geolocation step 0, tree node by node",
                              GeolocationWorkload(paper).problem(), node_by_node, repetitions)
             << threadScaling("paper geolocation step 0, N = 6, tree with tables",
                              GeolocationWorkload(paper).problem(), longer, repetitions)
             << threadScaling("n = 3, m = 10 step 0, tree with tables",
                              GeolocationWorkload(larger).problem(), plain, repetitions);
      SplamMissionConfig splam_config = paperSplam(scenarios);
      SplamWorkload splam(splam_config);
      splam.warmUp(static_cast<int>(splam_config.features.size()), 3, 2000);
      TreeSearchOptions splam_options;
      splam_options.decisions = splam_horizon;
      report << threadScaling("SPLAM tree, N = " + std::to_string(splam_horizon), splam.problem(),
                              splam_options, repetitions)
             << "\n";
    }
  } catch (const std::exception& error) {
    std::cerr << "igmpc_planning_benchmark: " << error.what() << "\n";
    return 1;
  }
  std::cout << report.str();
  if (!out.empty()) {
    try {
      igmpc::writeTextFile(out, report.str());
    } catch (const std::exception& error) {
      std::cerr << "igmpc_planning_benchmark: " << error.what() << "\n";
      return 1;
    }
  }
  return 0;
}
