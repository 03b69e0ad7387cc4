// SPDX-License-Identifier: Apache-2.0
#pragma once

// Random geolocation scenarios for the planner stress run (bench/stress_main.cc): the scenarios a
// field user flies beyond the paper's, as scenario text, so each one passes through the loader and
// a failing one can be saved and flown again with `igmpc run`.

#include <cstdint>
#include <string>

namespace igmpc::bench {

/// What a stress scenario was drawn with, for the report's breakdown.
struct StressScenario {
  std::string text;      ///< Protobuf text of the scenario (docs/scenarios.md).
  std::string strategy;  ///< "mpc", "greedy", "fixed" or "random".
  std::string label;     ///< Strategy and horizon, e.g. "mpc N=3", "mpc cd N=4".
  int uavs = 0;
  int targets = 0;
  double bank_limit_deg = 0.0;
  bool start_inside_zone = false;  ///< A UAV was placed inside a target's zone at step 0.
};

/// Draws scenario `index` of the stress run seeded `seed`, `steps` steps long: 1-3 UAVs and 1-6
/// targets in a box of 1.2-3 km, bank limits 15-45 deg, roll-rate limits (or none), 3 or 5 roll
/// options, priors of 5-60 m, some targets near the boundary, some starts next to a zone (and one
/// in 20 inside one), and a strategy (mpc with N = 2..5 and exact or coordinate-descent team
/// search, greedy, fixed or random). Every start leaves a loiter circle at the bank limit inside
/// the area, so staying inside is always possible. `deadline_seconds` > 0 sets the planner's
/// deadline; `refine` turns on Ipopt refinement for mpc.
StressScenario stressScenario(std::uint64_t seed, int index, int steps, double deadline_seconds,
                              bool refine);

}  // namespace igmpc::bench
