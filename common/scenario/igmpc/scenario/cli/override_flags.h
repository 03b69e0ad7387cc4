// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "igmpc/planning/planner_settings.h"
#include "igmpc/scenario/scenario_overrides.h"

namespace igmpc {

/// The scenario-override flags (ScenarioOverrides), defined once for `igmpc run` and the
/// runtime processes: --strategy, --horizon, --max-doublings, --options, --steps, --seed and,
/// where the command takes it, --refine. Only flags given on the command line override.
struct OverrideFlags {
  std::string strategy;
  int horizon = 0;
  int max_doublings = 0;
  int options = 0;
  std::string refine;
  int steps = 0;
  std::uint64_t seed = 0;
  CLI::Option* strategy_flag = nullptr;
  CLI::Option* horizon_flag = nullptr;
  CLI::Option* max_doublings_flag = nullptr;
  CLI::Option* options_flag = nullptr;
  CLI::Option* refine_flag = nullptr;  ///< Null where the command does not take --refine.
  CLI::Option* steps_flag = nullptr;
  CLI::Option* seed_flag = nullptr;

  /// Whether the flag set includes --refine (the runtime's coordinator has its own).
  enum class Refine { kIncluded, kLeftOut };

  /// Adds the flags to `app`, writing into this object.
  void addTo(CLI::App& app, Refine refine_flag_wanted) {
    strategy_flag = app.add_option("--strategy", strategy, "Control strategy (Section 4)")
                        ->type_name("NAME")
                        ->check(CLI::IsMember({"mpc", "greedy", "fixed", "random"}));
    horizon_flag =
        app.add_option("--horizon", horizon, "Planning horizon N in decisions, 1 to 12 (mpc only)")
            ->type_name("N");
    max_doublings_flag =
        app.add_option("--max-doublings", max_doublings,
                       "Times a plan that gains nothing may double its horizon, 0 to 8")
            ->type_name("D");
    options_flag = app.add_option("--options", options,
                                  "Keep the first K control options (Nw) of every robot, in the "
                                  "file's order; K must not exceed any robot's count")
                       ->type_name("K");
    if (refine_flag_wanted == Refine::kIncluded) {
      refine_flag = app.add_option("--refine", refine,
                                   "Refine each EETS plan with Ipopt (Section 3.3.2; geolocation "
                                   "only)")
                        ->type_name("NAME")
                        ->check(CLI::IsMember({"ipopt", "none"}));
    }
    steps_flag =
        app.add_option("--steps", steps, "Mission length T_0 in steps (>= 1)")->type_name("T");
    seed_flag = app.add_option("--seed", seed, "Seed of every random stream of the run")
                    ->type_name("S")
                    ->transform(CLI::Validator(checkSeedFlag, "in [0, 2^64 - 1]"));
  }

  /// The overrides the command line gave.
  ScenarioOverrides overrides() const {
    ScenarioOverrides result;
    if (strategy_flag->count() > 0) result.strategy = parseStrategy(strategy);
    if (horizon_flag->count() > 0) result.horizon = horizon;
    if (max_doublings_flag->count() > 0) result.max_doublings = max_doublings;
    if (options_flag->count() > 0) result.options = options;
    if (refine_flag != nullptr && refine_flag->count() > 0) result.refine = refine == "ipopt";
    if (steps_flag->count() > 0) result.steps = steps;
    if (seed_flag->count() > 0) result.seed = seed;
    return result;
  }
};

}  // namespace igmpc
