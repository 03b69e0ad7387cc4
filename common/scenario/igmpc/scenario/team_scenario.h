// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>

namespace igmpc {

/// A geolocation scenario for scaling runs (deploy/scale-test.sh, `igmpc scenario team`): the
/// targets on a square grid 150 m apart in the middle of the working area, the UAVs on a circle
/// 120 m outside the grid flying tangentially at distinct altitudes (100 m + 10 m per UAV),
/// 400 m of area beyond the circle, the paper's airframe and camera otherwise.
struct TeamScenario {
  int uavs = 2;                     ///< n, >= 1.
  int targets = 3;                  ///< m, >= 1.
  int steps = 10;                   ///< T_0, >= 1.
  std::string strategy = "greedy";  ///< mpc, greedy, fixed or random.
  int horizon = 1;                  ///< N for mpc, in [1, 12].
  int options = 3;                  ///< Roll options per UAV, the first K of {0, -30, 30} deg.

  /// Empty if the generator can write this team, else the first bad field and why; the steps,
  /// strategy and horizon are checked by the loader (parseScenario) like any file's.
  std::string validate() const;
};

/// The scenario in Protobuf text format (docs/scenarios.md), ready for loadScenario. Throws
/// InvalidArgument if `spec` is not valid.
std::string teamScenarioText(const TeamScenario& spec);

}  // namespace igmpc
