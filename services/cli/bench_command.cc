// SPDX-License-Identifier: Apache-2.0
// `igmpc bench [--out DIR] [--quick] [--deadlines-only]`: planning time per step and nodes
// expanded of every planner variant against robots n, horizon N and targets m, SPLAM, the anytime
// planner for a large team, and how late every planner answers under a deadline, all in one run
// (docs/performance.md). Prints the tables, writes CSV, Markdown, SVG plots and report.html;
// exits 1 if the exact planners ever disagree. The measurements and the files are the bench
// library's (common/bench/igmpc/bench); this file holds the flags.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "igmpc/bench/bench_report.h"
#include "igmpc/bench/bench_run.h"
#include "igmpc/bench/bench_summary.h"
#include "igmpc/logging.h"
#include "igmpc/scenario/scenario.h"
#include "igmpc/scenario/shipped_files.h"
#include "subcommand_registry.h"

#if defined(IGMPC_HAVE_IPOPT_REFINER)
#include "igmpc/refine/ipopt_geolocation_refiner.h"
#endif

namespace igmpc::cli {
namespace {

struct BenchOptions {
  std::string out = "runs/bench";
  bench::BenchSettings settings;
};

void runBench(const BenchOptions& options, const std::string& command) {
#if defined(IGMPC_HAVE_IPOPT_REFINER)
  IpoptGeolocationRefiner ipopt;
  GeolocationRefiner* refiner = &ipopt;
#else
  GeolocationRefiner* refiner = nullptr;
  log()->warn("bench: built without the Ipopt refiner: deadlines measured without refinement");
#endif
  const auto start = std::chrono::steady_clock::now();
  bench::BenchRun run = bench::measureBench(options.settings, refiner);
  run.command = command;
  const std::string markdown = bench::writeBenchReport(run, options.out);
  std::printf("%s\nfiles: %s/bench.csv, bench.md, plans.csv, *.svg, report.html\n",
              markdown.c_str(), options.out.c_str());
  log()->info("bench: done in {:.1f} s",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  if (const int mismatches = bench::exactMismatches(run); mismatches > 0) {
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
  command->add_flag("--quick", options->settings.quick,
                    "Small trees and two steps per workload (under a minute, for the tests)");
  command->add_flag("--deadlines-only", options->settings.deadlines_only,
                    "Only the deadline measurement (every planner under a deadline, with and "
                    "without Ipopt)");
  command
      ->add_option("--scenarios", options->settings.scenarios, "Directory of the shipped scenarios")
      ->capture_default_str();
  command
      ->add_option("--steps", options->settings.steps,
                   "Mission steps per workload (default 10, quick 2)")
      ->check(CLI::Range(1, 100000));
  command->callback([options]() {
    bench::BenchSettings& settings = options->settings;
    std::string line = "igmpc bench --out " + options->out;
    if (settings.quick) line += " --quick";
    if (settings.deadlines_only) line += " --deadlines-only";
    if (settings.steps > 0) line += " --steps " + std::to_string(settings.steps);
    if (settings.scenarios != "scenarios") line += " --scenarios " + settings.scenarios;
    // The default "scenarios" is the shipped folder when there is none here.
    settings.scenarios = resolveShippedPath(settings.scenarios);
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
