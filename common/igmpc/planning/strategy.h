#pragma once

#include <random>
#include <span>
#include <string>
#include <vector>

#include "igmpc/core/error.h"
#include "igmpc/planning/exhaustive_tree_search.h"
#include "igmpc/planning/plan.h"

namespace igmpc {

/// Control strategies of Section 4: MPC with EETS, the greedy one-step method, a fixed control
/// and a random admissible option per step.
enum class Strategy { kMpc, kGreedy, kFixed, kRandom };

std::string strategyName(Strategy strategy);
/// Parses "mpc", "greedy", "fixed" or "random"; throws InvalidArgument otherwise.
Strategy parseStrategy(const std::string& text);

/// Planner settings shared by both missions.
struct PlannerSettings {
  Strategy strategy = Strategy::kMpc;
  int horizon = 5;             ///< N (decisions) for mpc; greedy always uses 1.
  int max_doublings = 3;       ///< Horizon doublings allowed when nothing is gained.
  bool refine = false;         ///< Continuous refinement of the EETS plan (mpc only).
  double deadline_seconds = 1e30;  ///< Planning budget per step; the best-so-far is used after.

  /// Empty if valid, else the first bad field and why.
  std::string validate() const;
};

/// Plans one step of `problem` with the configured strategy. `fixed_controls` is the joint control
/// of the fixed strategy; `random` draws the random strategy's choice.
template <typename Problem>
Plan<typename Problem::Control> planWithStrategy(
    const Problem& problem, const PlannerSettings& settings,
    std::span<const typename Problem::Control> fixed_controls, std::mt19937_64& random,
    const Deadline& deadline) {
  using Control = typename Problem::Control;
  switch (settings.strategy) {
    case Strategy::kMpc:
    case Strategy::kGreedy: {
      TreeSearchOptions options;
      options.decisions = settings.strategy == Strategy::kGreedy ? 1 : settings.horizon;
      options.max_doublings = settings.max_doublings;
      return ExhaustiveTreeSearch<Problem>(options).solve(problem, deadline);
    }
    case Strategy::kFixed: {
      Plan<Control> plan;
      plan.controls.emplace_back(fixed_controls.begin(), fixed_controls.end());
      plan.status = PlannerStatus::kExactSolution;
      return plan;
    }
    case Strategy::kRandom: {
      // Uniform over the joint options whose first step is feasible (over all if none is).
      std::vector<std::vector<Control>> feasible, all;
      std::vector<int> digits(problem.robotCount(), 0);
      typename Problem::Node child;
      while (true) {
        std::vector<Control> joint;
        for (int i = 0; i < problem.robotCount(); ++i) joint.push_back(problem.options(i)[digits[i]]);
        if (problem.expand(problem.root(), joint, 1, &child) && problem.viable(child)) {
          feasible.push_back(joint);
        }
        all.push_back(std::move(joint));
        int i = problem.robotCount() - 1;
        while (i >= 0 && ++digits[i] == static_cast<int>(problem.options(i).size())) digits[i--] = 0;
        if (i < 0) break;
      }
      const auto& pool = feasible.empty() ? all : feasible;
      std::uniform_int_distribution<std::size_t> pick(0, pool.size() - 1);
      Plan<Control> plan;
      plan.controls.push_back(pool[pick(random)]);
      plan.status = feasible.empty() ? PlannerStatus::kInfeasible : PlannerStatus::kExactSolution;
      return plan;
    }
  }
  throw InvalidArgument("planWithStrategy: unknown strategy");
}

}  // namespace igmpc
