// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "igmpc/experiments/trial_runner.h"
#include "igmpc/planning/plan_refiner.h"

namespace igmpc::experiments {

/// A process-noise level of Table 1: velocity variance [(m/s)^2] and turn-rate variance
/// [(deg/s)^2], the paper's "sigma^2 Vel noise" and "sigma^2 Turn noise".
struct NoiseLevel {
  double velocity_variance;
  double turn_variance_deg2;
};

/// The paper's four levels, 0.03/3 to 0.06/6.
const std::vector<NoiseLevel>& paperNoiseLevels();

/// Parses "VELOCITY/TURN" (e.g. "0.03/3"); throws std::invalid_argument saying what was expected.
NoiseLevel parseNoiseLevel(const std::string& text);

/// "0.03/3": how a level is written on the command line, labelled in results.csv and headed in
/// the table. Two levels are the same level when their names are.
std::string noiseLevelName(const NoiseLevel& level);

/// How table1 sets P(0)'s robot block at each noise level.
enum class InitialCovariance {
  kOneStepProcessNoise,  ///< F2 Sigma F2^T of the level at the initial pose (the shipped reading).
  kScenario,             ///< The scenario's initial_pose_stddev at every level.
};

/// Settings of `igmpc experiment table1|table2`.
struct ExperimentOptions {
  std::string scenario;  ///< Base scenario file.
  std::string out;       ///< Output directory (results.csv, table.md, figures, report).
  int trials = 10;       ///< Trials per cell; trial t uses seed base_seed + t.
  std::uint64_t base_seed = 1;
  int jobs = 2;               ///< Trials run in parallel.
  std::vector<int> horizons;  ///< MPC horizons N (beside fixed and greedy).
  /// table1: the mission length T0; table2: the steps at which Info is read (one run of the
  /// longest, since a receding-horizon plan never depends on T0).
  std::vector<int> steps;
  std::optional<int> max_doublings;  ///< Replaces the scenario's planner.max_doublings.
  std::vector<NoiseLevel> noise_levels = paperNoiseLevels();  ///< table1's columns.
  InitialCovariance initial_covariance = InitialCovariance::kOneStepProcessNoise;  ///< table1.
  /// table1: the simulated robot's control noise over the level's (the filter's), >= 0.
  double simulated_noise_scale = 1.0;
  /// table2: a refiner of MPC plans (the paper's EETS + SQP). When set, every MPC row is run
  /// twice: plain EETS, and refined by a fresh refiner of `make` per trial, labelled
  /// "mpc+NAME" in results.csv and "N + NAME" in the table.
  struct Refiner {
    std::string name;  ///< "ipopt": the label of the refined rows.
    std::function<std::unique_ptr<GeolocationRefiner>()> make;
  };
  std::optional<Refiner> refiner;
  /// Told (done, total) each time a trial's row is durable (TrialRunner::run); may be empty.
  TrialRunner::Progress progress;
};

/// Table 1 of the paper (Section 4.1.2): SPLAM, sensor limits removed, Nw = 3, one column per
/// process-noise level (the paper's four by default); strategies fixed, greedy and MPC with
/// `horizons`; Trc = mean trace(P)/rows, R = Trc / Trc(greedy).
void runTable1(const ExperimentOptions& options);

/// Table 2 of the paper (Section 4.2.1): geolocation, Nw = 3; fixed, greedy and MPC with
/// `horizons`; Info = min eig(I(T0)) at each of `steps`, Ratio = Info / Info(greedy).
void runTable2(const ExperimentOptions& options);

}  // namespace igmpc::experiments
