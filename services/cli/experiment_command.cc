// SPDX-License-Identifier: Apache-2.0
// `igmpc experiment table1|table2`: the paper's Tables 1 and 2 from one command each.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <thread>

#include "igmpc/experiments/paper_tables.h"
#include "igmpc/scenario/scenario.h"
#include "igmpc/scenario/scenario_overrides.h"
#include "igmpc/scenario/shipped_files.h"
#include "progress_line.h"
#include "subcommand_registry.h"

#if defined(IGMPC_HAVE_IPOPT_REFINER)
#include "igmpc/refine/ipopt_geolocation_refiner.h"
#endif

namespace igmpc::cli {
namespace {

using namespace igmpc::experiments;  // NOLINT: the tables this command runs

/// Adds one table's subcommand, whose options write into `options`; `run` is runTable1 or
/// runTable2.
CLI::App* addTable(CLI::App* experiment, const std::string& name, const std::string& description,
                   std::shared_ptr<ExperimentOptions> options, int steps_max,
                   void (*run)(const ExperimentOptions&)) {
  CLI::App* table = experiment->add_subcommand(name, description);
  table->add_option("--scenario", options->scenario, "Base scenario file")->capture_default_str();
  table->add_option("--trials", options->trials, "Trials per cell (seeds SEED..SEED+trials-1)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  table->add_option("--seed", options->base_seed, "Seed of trial 0")
      ->capture_default_str()
      ->transform(CLI::Validator(checkSeedFlag, "in [0, 2^64 - 1]"));
  table->add_option("--jobs", options->jobs, "Trials run in parallel (default: the cores)")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  table->add_option("--horizons", options->horizons, "MPC horizons N, comma separated")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::Range(2, 12));
  table
      ->add_option("--steps", options->steps,
                   steps_max == 1 ? "Mission length T0"
                                  : "Steps at which Info is read, comma separated (one run of "
                                    "the longest)")
      ->delimiter(',')
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  table
      ->add_option("--max-doublings", options->max_doublings,
                   "Horizon doublings allowed (default: the scenario's)")
      ->check(CLI::Range(0, 8));
  table->add_option("--out", options->out, "Output directory; rerun the same command to resume")
      ->capture_default_str();
  table->callback([options, run, steps_max, name]() {
    if (steps_max == 1 && options->steps.size() != 1) {
      throw CommandFailure(2, "igmpc experiment " + name + ": --steps takes one value");
    }
    // Trial t runs with seed SEED + t: the last one must not wrap around to seed 0.
    if (options->base_seed > std::numeric_limits<std::uint64_t>::max() -
                                 static_cast<std::uint64_t>(options->trials - 1)) {
      throw CommandFailure(2, "igmpc experiment " + name + ": --seed " +
                                  std::to_string(options->base_seed) + " with --trials " +
                                  std::to_string(options->trials) +
                                  ": the last trial's seed would exceed 2^64 - 1");
    }
    // A relative path missing from here is looked for among the shipped files, so the default
    // works from any folder and after install.
    options->scenario = resolveShippedPath(options->scenario);
    // On a terminal one line rewritten in place; in a log a line per trial whose row is durable.
    auto progress = std::make_shared<ProgressLine>("igmpc experiment " + name, "trials",
                                                   ProgressLine::LogEvery::kItem);
    options->progress = [progress](int done, int total) { (*progress)(done, total); };
    try {
      run(*options);
    } catch (const ScenarioError& error) {
      throw CommandFailure(2, error.what());
    } catch (const std::exception& error) {
      throw CommandFailure(1, "igmpc experiment " + name + ": " + error.what());
    }
  });
  return table;
}

/// table1's own options: the noise levels (its columns) and how P(0) is set at each.
void addTable1Options(CLI::App* table, const std::shared_ptr<ExperimentOptions>& options) {
  std::string paper_levels;
  for (const NoiseLevel& level : paperNoiseLevels()) {
    paper_levels += (paper_levels.empty() ? "" : ",") + noiseLevelName(level);
  }
  table
      ->add_option_function<std::vector<std::string>>(
          "--noise-levels",
          [options](const std::vector<std::string>& texts) {
            options->noise_levels.clear();
            for (const std::string& text : texts) {
              try {
                options->noise_levels.push_back(parseNoiseLevel(text));
              } catch (const std::invalid_argument& error) {
                throw CLI::ValidationError("--noise-levels", error.what());
              }
            }
          },
          "Process-noise levels, the table's columns: velocity variance [(m/s)^2] / turn-rate "
          "variance [(deg/s)^2], comma separated")
      ->delimiter(',')
      ->type_name("VELOCITY/TURN")
      ->default_str(paper_levels);
  const std::map<std::string, InitialCovariance> readings{
      {"one-step", InitialCovariance::kOneStepProcessNoise},
      {"scenario", InitialCovariance::kScenario}};
  table
      ->add_option("--initial-covariance", options->initial_covariance,
                   "P(0)'s robot block at each level: one-step (one step of that level's process "
                   "noise from an exact start) or scenario (the scenario's initial_pose_stddev)")
      ->transform(
          CLI::CheckedTransformer(readings, CLI::ignore_case).description("{one-step,scenario}"))
      ->default_str("one-step");
  table
      ->add_option("--simulated-noise-scale", options->simulated_noise_scale,
                   "The simulated robot's control noise over the level's, which the filter and "
                   "planner keep (0: the robot follows its controls exactly)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
}

/// table2's own option: `--refine ipopt` adds every MPC row refined by Ipopt, as the paper
/// combines EETS with SQP (Table 1's SPLAM has no refiner: refinement is the geolocation
/// planner's).
void addTable2Options(CLI::App* table, const std::shared_ptr<ExperimentOptions>& options) {
  table
      ->add_option_function<std::string>(
          "--refine",
          [options](const std::string& refiner) {
            if (refiner == "none") {
              options->refiner.reset();
              return;
            }
#if defined(IGMPC_HAVE_IPOPT_REFINER)
            options->refiner = ExperimentOptions::Refiner{
                "ipopt", [] { return std::make_unique<IpoptGeolocationRefiner>(); }};
#else
            throw CommandFailure(2,
                                 "igmpc experiment table2: --refine ipopt: this igmpc was built "
                                 "without the Ipopt refiner (igmpc::refine)");
#endif
          },
          "none: EETS alone (the default); ipopt: also every MPC row with its plans refined by "
          "Ipopt (the paper's EETS + SQP), as rows \"N + ipopt\"")
      ->check(CLI::IsMember({"none", "ipopt"}))
      ->default_str("none");
}

void addExperimentCommand(CLI::App& app) {
  CLI::App* experiment = app.add_subcommand(
      "experiment",
      "Reproduce the paper's tables: results.csv, table.md, SVG figures and report.html");
  experiment->require_subcommand(1);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  auto table1 = std::make_shared<ExperimentOptions>();
  table1->scenario = "scenarios/splam_table1.textproto";
  table1->out = "runs/table1";
  table1->jobs = cores;
  table1->horizons = {3, 5, 7};
  table1->steps = {1000};
  addTable1Options(
      addTable(experiment, "table1",
               "Table 1: SPLAM with the sensor limits removed, Nw = 3, four process-noise levels",
               table1, 1, runTable1),
      table1);

  auto table2 = std::make_shared<ExperimentOptions>();
  table2->scenario = "scenarios/geolocation_paper.textproto";
  table2->out = "runs/table2";
  table2->jobs = cores;
  table2->horizons = {2, 3, 4, 5};
  table2->steps = {50, 500};
  addTable2Options(
      addTable(experiment, "table2",
               "Table 2: geolocation, 2 UAVs, 3 targets, Nw = 3, Info at 50 and 500 steps", table2,
               2, runTable2),
      table2);
}

const SubcommandRegistration kExperimentRegistration("experiment", addExperimentCommand);

}  // namespace
}  // namespace igmpc::cli
