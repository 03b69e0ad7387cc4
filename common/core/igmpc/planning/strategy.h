// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <random>
#include <span>
#include <string>
#include <vector>

#include "igmpc/core/error.h"
#include "igmpc/planning/committed_plan.h"
#include "igmpc/planning/exhaustive_tree_search.h"
#include "igmpc/planning/plan.h"
#include "igmpc/planning/planner_settings.h"

namespace igmpc {

/// Plans one step of `problem` with the configured strategy. `fixed_controls` is the joint control
/// of the fixed strategy; `random` draws the random strategy's choice. `previous` (may be null)
/// is the last step's plan: mpc flies it on when it ties with the new optimum
/// (keepCommittedPlanOnTies).
template <typename Problem>
Plan<typename Problem::Control> planWithStrategy(
    const Problem& problem, const PlannerSettings& settings,
    std::span<const typename Problem::Control> fixed_controls, std::mt19937_64& random,
    const Deadline& deadline, const Plan<typename Problem::Control>* previous = nullptr) {
  using Control = typename Problem::Control;
  switch (settings.strategy) {
    case Strategy::kMpc:
    case Strategy::kGreedy: {
      TreeSearchOptions options;
      options.decisions = settings.strategy == Strategy::kGreedy ? 1 : settings.horizon;
      options.max_doublings = settings.max_doublings;
      options.threads = settings.threads;
      Plan<Control> plan = ExhaustiveTreeSearch<Problem>(options).solve(problem, deadline);
      if (settings.strategy == Strategy::kMpc && previous != nullptr) {
        keepCommittedPlanOnTies(problem, *previous, &plan);
      }
      return plan;
    }
    case Strategy::kFixed: {
      // The constant control, unless its next step breaks a hard constraint or ends where no
      // safe continuation exists (viable): then no plan, and the mission's safety fallback acts
      // (as the paper's random robot stops and turns at the border).
      Plan<Control> plan;
      std::vector<Control> joint(fixed_controls.begin(), fixed_controls.end());
      typename Problem::Node child;
      if (!problem.expand(problem.root(), joint, 1, &child) || !problem.viable(child)) return plan;
      plan.controls.push_back(std::move(joint));
      plan.status = PlannerStatus::kExactSolution;
      return plan;
    }
    case Strategy::kRandom: {
      // Uniform over the joint options whose first step is feasible and viable.
      std::vector<std::vector<Control>> feasible;
      std::vector<int> digits(problem.robotCount(), 0);
      typename Problem::Node child;
      while (true) {
        std::vector<Control> joint;
        for (int i = 0; i < problem.robotCount(); ++i)
          joint.push_back(problem.options(i)[digits[i]]);
        if (problem.expand(problem.root(), joint, 1, &child) && problem.viable(child)) {
          feasible.push_back(std::move(joint));
        }
        int i = problem.robotCount() - 1;
        while (i >= 0 && ++digits[i] == static_cast<int>(problem.options(i).size()))
          digits[i--] = 0;
        if (i < 0) break;
      }
      Plan<Control> plan;  // empty when nothing is feasible: the mission's fallback acts
      if (feasible.empty()) return plan;
      std::uniform_int_distribution<std::size_t> pick(0, feasible.size() - 1);
      plan.controls.push_back(feasible[pick(random)]);
      plan.status = PlannerStatus::kExactSolution;
      return plan;
    }
  }
  throw InvalidArgument("planWithStrategy: unknown strategy");
}

}  // namespace igmpc
