// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "igmpc/core/clock.h"

namespace igmpc {

/// How a planner's search ended (as OMPL's PlannerStatus).
enum class PlannerStatus {
  kExactSolution,        ///< The whole tree was searched: the plan is optimal among the options.
  kApproximateSolution,  ///< A local optimum of a planner that does not search the whole joint
                         ///< tree (coordinate descent: no robot can improve the plan alone).
  kTimeout,              ///< The deadline passed: the plan is the best found so far.
  kInfeasible,           ///< No sequence of the full horizon satisfies the hard constraints; the
                         ///< plan is the best of the longest feasible prefixes (possibly empty).
};

/// "exact", "approximate", "timeout" or "infeasible" (run.json's word).
std::string plannerStatusName(PlannerStatus status);

/// When a planner must answer by.
struct Deadline {
  Clock::time_point at = Clock::time_point::max();  ///< The time to answer by; max(): never.
  /// When set and true, the deadline has passed whatever the time: a process asked to stop
  /// (SIGTERM) ends its planning at once with the best plan so far (null: no such flag).
  const std::atomic<bool>* cancel = nullptr;

  /// A deadline that never passes (unless cancelled).
  static Deadline never() { return {}; }
  /// `seconds` [s] from now; never() for 1e9 s or more.
  static Deadline in(double seconds);
  /// True once the time is reached or the cancel flag is set.
  bool passed() const {
    return (cancel != nullptr && cancel->load(std::memory_order_relaxed)) ||
           (at != Clock::time_point::max() && Clock::now() >= at);
  }
  /// Seconds until `at` [s] (negative once passed); infinity for never.
  double secondsLeft() const;
  /// This deadline moved `seconds` earlier (never stays never), with the same cancel flag.
  Deadline earlier(double seconds) const;
  /// This deadline, also passed once `*flag` is true.
  Deadline cancelledBy(const std::atomic<bool>* flag) const {
    Deadline cancelled = *this;
    cancelled.cancel = flag;
    return cancelled;
  }
};

/// An N-step plan for n robots (eq. 21). `controls[t][i]` is robot i's control at step k + t.
template <typename Control>
struct Plan {
  std::vector<std::vector<Control>> controls;  ///< [step][robot]: N steps of n controls.
  /// Option chosen per decision and robot (a decision covers `hold_steps` steps); empty for
  /// planners that do not choose among options.
  std::vector<std::vector<int>> options;
  int hold_steps = 1;  ///< Steps each decision is held (doubles with horizon doubling).
  int doublings = 0;   ///< Horizon doublings performed before this plan was found.
  double score = -std::numeric_limits<double>::infinity();  ///< Predicted; higher is better.
  /// The problem's tie-break score of the plan (HasTieBreak in exhaustive_tree_search.h), which
  /// ranks plans of equal score; -infinity when the search had no tie-break.
  double tie_break_score = -std::numeric_limits<double>::infinity();
  /// The problem's long-term reward of the plan's end state (HasLongTermReward in
  /// exhaustive_tree_search.h), which ranks plans equal on score and tie-break score;
  /// -infinity when the search had none.
  double long_term_reward = -std::numeric_limits<double>::infinity();
  bool gains_information = false;  ///< Some observation is predicted along the plan.
  PlannerStatus status = PlannerStatus::kInfeasible;  ///< How the search that found it ended.
  std::int64_t nodes_expanded = 0;                    ///< Search nodes expanded to find it.

  /// The number of steps it covers.
  int horizonSteps() const { return static_cast<int>(controls.size()); }
  /// True if it has no step.
  bool empty() const { return controls.empty(); }
};

}  // namespace igmpc
