// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <utility>
#include <vector>

#include "igmpc/planning/exhaustive_tree_search.h"
#include "igmpc/planning/plan.h"

namespace igmpc {

/// Tie-break against procrastination in receding-horizon planning. The objective is read at the
/// end of the horizon (J(k + N)), so a plan that reaches a view at its last step scores the same
/// as one that reaches it at its first, and the same view can slide to the end of every new plan:
/// in the paper's geolocation mission the planner predicted the same gain for 30 steps in a row
/// and observed nothing. Among equally good plans, this keeps the previous step's plan shifted
/// by one step (its last control held once more) if it is feasible, viable and scores at least
/// as well as `best` (and, for a problem with a tie-break, no worse on it when the scores are
/// equal, and with a long-term reward, no worse on it when both are equal); the optimum is
/// unchanged, only which of the optimal plans is flown. Applies to plans of single-step decisions
/// of the same length (no doubling in either); others are left. `Problem` is a tree-search problem
/// with rollout(), viable() and score() (GeolocationPrediction, SplamPrediction).
template <typename Problem>
void keepCommittedPlanOnTies(const Problem& problem,
                             const Plan<typename Problem::Control>& previous,
                             Plan<typename Problem::Control>* best) {
  if (best->empty() || previous.horizonSteps() < 2 || previous.hold_steps != 1 ||
      best->hold_steps != 1 || previous.horizonSteps() != best->horizonSteps()) {
    return;
  }
  std::vector<std::vector<typename Problem::Control>> shifted(previous.controls.begin() + 1,
                                                              previous.controls.end());
  shifted.push_back(previous.controls.back());
  const auto node = problem.rollout(shifted);
  if (!node || !problem.viable(*node)) return;
  const double score = problem.score(*node);
  if (score < best->score) return;
  double tie_break_score = best->tie_break_score;
  bool tie_break_equal = true;  // equal on the tie-break (none: every plan ties on it)
  if constexpr (HasTieBreak<Problem>) {
    // With a tie-break the plans are ranked lexicographically: the committed plan must not
    // lose on it either.
    if (problem.hasTieBreak()) {
      tie_break_score = problem.tieBreakScore(*node);
      if (score == best->score && tie_break_score < best->tie_break_score) return;
      tie_break_equal = tie_break_score == best->tie_break_score;
    }
  }
  double long_term_reward = best->long_term_reward;
  if constexpr (HasLongTermReward<Problem>) {
    // Nor, where both objectives tie, on the long-term reward, which ranks third.
    if (problem.hasLongTermReward()) {
      long_term_reward = problem.longTermReward(*node);
      if (score == best->score && tie_break_equal && long_term_reward < best->long_term_reward) {
        return;
      }
    }
  }
  best->controls = std::move(shifted);
  best->score = score;
  best->tie_break_score = tie_break_score;
  best->long_term_reward = long_term_reward;
  if (previous.options.size() == previous.controls.size()) {
    best->options.assign(previous.options.begin() + 1, previous.options.end());
    best->options.push_back(previous.options.back());
  } else {
    best->options.clear();
  }
}

}  // namespace igmpc
