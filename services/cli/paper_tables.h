#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace igmpc::cli {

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
};

/// Table 1 of the paper (Section 4.1.2): SPLAM, sensor limits removed, Nw = 3, four process-noise
/// levels; strategies fixed, greedy and MPC with `horizons`; Trc = mean trace(P)/rows, R =
/// Trc / Trc(greedy).
void runTable1(const ExperimentOptions& options);

/// Table 2 of the paper (Section 4.2.1): geolocation, Nw = 3; fixed, greedy and MPC with
/// `horizons`; Info = min eig(I(T0)) at each of `steps`, Ratio = Info / Info(greedy).
void runTable2(const ExperimentOptions& options);

}  // namespace igmpc::cli
