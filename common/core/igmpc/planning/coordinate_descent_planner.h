// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

#include "igmpc/planning/geolocation_prediction.h"
#include "igmpc/planning/plan.h"

namespace igmpc {

/// Settings of CoordinateDescentPlanner.
struct CoordinateDescentOptions {
  int decisions = 5;      ///< N: decisions per plan, as TreeSearchOptions::decisions.
  int max_doublings = 3;  ///< Horizon doublings when nothing is gained, as in the EETS.
  /// Rounds of improvement after the seed (a round searches every robot, or every block, once):
  /// a bound on the work when the deadline is far (the search ends by itself when converged).
  int max_rounds = 100;
  /// Once a round of single robots changes nothing, blocks of up to this many robots are
  /// searched jointly (each block's EETS over Nw^(N b) sequences, the others held fixed), in
  /// [1, 4]. With 2 a team of two ends at the exact optimum of its hold (within
  /// relative_improvement); 1 is plain coordinate descent over single robots.
  int max_block_robots = 2;
  /// A robot's new sequence replaces its current one only if the joint objective rises by more
  /// than this fraction of its magnitude: round-off-sized changes cannot cycle.
  double relative_improvement = 1e-12;
  /// On a plateau of a min- or max-eigenvalue objective (no robot alone can move it, for example
  /// while several targets tie for the minimum) a robot may still change its sequence to one
  /// that gathers more information (log det of the predicted information) without lowering the
  /// objective, so that the robots after it can raise the objective. Blocks of several robots
  /// are searched on the objective alone.
  bool tie_break = true;

  /// Empty if valid, else the first bad field and why.
  std::string validate() const;
};

/// How a coordinate-descent solve ended.
enum class CoordinateDescentStatus {
  kConverged,   ///< A round of the largest blocks changed nothing: no robot, nor block of
                ///< max_block_robots, can improve the plan alone.
  kDeadline,    ///< The deadline passed first: the plan is the best reached by then.
  kRoundLimit,  ///< max_rounds rounds ran and the last one still improved the plan.
  kInfeasible,  ///< A robot has no sequence of the full horizon within the hard constraints at
                ///< any hold: no plan (the caller's safety fallback acts).
};

/// "converged", "deadline", "round_limit" or "infeasible".
std::string coordinateDescentStatusName(CoordinateDescentStatus status);

/// What a coordinate-descent solve returns.
struct CoordinateDescentResult {
  /// The joint plan; its score is the joint objective predicted by rolling the whole plan out
  /// (as the EETS scores a leaf). Plan status: kApproximateSolution when converged or at the
  /// round limit, kTimeout at the deadline, kInfeasible (empty plan) when infeasible.
  Plan<double> plan;
  CoordinateDescentStatus status = CoordinateDescentStatus::kInfeasible;  ///< How it ended.
  double objective = 0.0;  ///< The measure of the plan's predicted information (plan.score).
  int rounds = 0;          ///< Improvement rounds (of single robots or blocks) after the seed.
  int seeded_robots = 0;   ///< Robots whose seed was the previous plan shifted by one step.
  /// The joint objective after the seed, then after each completed round (never decreasing).
  std::vector<double> objective_by_round;
};

/// An anytime planner for teams whose joint tree (Nw^(N n) sequences) is out of reach: block
/// coordinate descent over the robots. Each robot in turn runs its own EETS over its Nw^N
/// sequences, with the other robots' current sequences held fixed, scored by the joint
/// objective (the others' predicted information is added to the prior, which is exact because
/// each UAV's observations depend on its own path only, Assumptions I and II). A robot's
/// sequence changes only when the joint objective rises, so every round ends no worse than the
/// last. When a round of single robots changes nothing, the pairs of robots are searched the same
/// way (max_block_robots), and single robots again after any pair moved; the search stops when
/// a round of the largest blocks changes nothing, at the deadline, or after max_rounds.
/// Min eig is flat for a single robot wherever targets tie for the minimum; there a robot's
/// sequence may also change to gather more information at the same objective (tie_break).
///
/// Seed: each robot's part of the previous step's plan shifted by one step (its last decision
/// repeated) if it is still feasible and viable, else, robot by robot, its best sequence given
/// the robots seeded before it (a sequential greedy over robots; on a plateau, the sequence that
/// gathers the most information at the same objective). The seed is always completed,
/// whatever the deadline: its cost is one search of Nw^N sequences per robot at most, and it is
/// what makes a plan within every constraint exist at the deadline. With one robot the seed is
/// that robot's EETS, so the objective is the exact optimum (the tie-break may then fly another
/// plan of the same objective that gathers more information).
///
/// Deadline: the searches stop early enough to assemble the plan in time, keeping in hand twice
/// the measured cost of that plus max(1 ms, 0.5% of the budget) for the scheduler, and a block
/// search starts only if the time left covers its set-up.
///
/// Hard constraints are the problem's own (GeolocationPrediction::expand and viable, for each
/// UAV alone, since they bind each UAV alone): every plan returned is feasible and viable for the
/// joint problem. The decision hold is common to the team and doubles, as in the EETS, when
/// nothing can be gained at the current one.
class CoordinateDescentPlanner {
 public:
  /// Throws InvalidArgument if the options are invalid.
  explicit CoordinateDescentPlanner(const CoordinateDescentOptions& options);

  /// `previous` (may be null) is the plan of the previous step, of which the first step has been
  /// executed since; a previous plan for another team size is ignored.
  CoordinateDescentResult solve(const GeolocationPrediction& problem, const Deadline& deadline,
                                const Plan<double>* previous = nullptr) const;

 private:
  CoordinateDescentOptions options_;
};

}  // namespace igmpc
