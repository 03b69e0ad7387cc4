// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "igmpc/planning/planner_settings.h"
#include "igmpc/scenario/scenario.h"

namespace igmpc {

/// Values that replace a scenario's own, as `igmpc run` flags and experiment sweeps set them.
/// An empty optional keeps the scenario's value.
struct ScenarioOverrides {
  std::optional<Strategy> strategy;  ///< --strategy
  std::optional<int> horizon;        ///< --horizon: N decisions, in [1, 12].
  std::optional<int> max_doublings;  ///< --max-doublings: horizon doublings allowed, in [0, 8].
  /// --options K: keep the first K options of every robot (roll or turn-rate options, in the
  /// file's tie-break order); K must not exceed any robot's count.
  std::optional<int> options;
  std::optional<bool> refine;         ///< --refine ipopt (true) or none (false).
  std::optional<int> steps;           ///< --steps: mission length T_0, >= 1.
  std::optional<std::uint64_t> seed;  ///< --seed
};

/// The scenario with `overrides` applied and checked. Throws ScenarioError with one line naming
/// the flag, for example "scenarios/x.textproto: --options: must be in [1, 3] (the options of
/// geolocation.robots[0]), got 5"; the input is left unchanged.
Scenario applyOverrides(const Scenario& scenario, const ScenarioOverrides& overrides);

/// `overrides` as "name=value" lines in a fixed order, only those set ("steps=40\nseed=7\n"):
/// what a run record's provenance keeps, and what a mission's tag digests.
std::string overridesText(const ScenarioOverrides& overrides);
/// The overrides of overridesText's `text`. Throws ScenarioError naming the line for anything
/// else.
ScenarioOverrides parseOverridesText(const std::string& text);

/// Checks `text` as the value of a seed flag (--seed) and returns what is wrong with it, or ""
/// if nothing. A seed is decimal digits only, at most 2^64 - 1. The flag parser alone read "-1",
/// 2^64 and any longer number as 2^64 - 1 (and "010" as octal 8), so such seeds ran with a seed
/// nobody asked for. Leading zeros are removed from `text` so that the parser reads the digits as
/// decimal. Written for CLI11: `->transform(CLI::Validator(checkSeedFlag, "SEED"))`.
std::string checkSeedFlag(std::string& text);

}  // namespace igmpc
