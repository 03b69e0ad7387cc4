// SPDX-License-Identifier: Apache-2.0
#pragma once

// The Exhaustive Expansion Tree Search (Section 3.3.1): its options, what a problem provides,
// and the search's declaration. The definitions are in exhaustive_tree_search_impl.h;
// exhaustive_tree_search.cc instantiates the search once for the production problems
// (GeolocationPrediction, SplamPrediction), which every other unit links to (the extern template
// declarations below). A unit that searches another problem includes
// exhaustive_tree_search_impl.h.

#include <concepts>
#include <span>
#include <vector>

#include "igmpc/core/error.h"
#include "igmpc/planning/geolocation_prediction.h"
#include "igmpc/planning/plan.h"
#include "igmpc/planning/splam_prediction.h"

namespace igmpc {

/// Settings of the Exhaustive Expansion Tree Search (Section 3.3.1).
struct TreeSearchOptions {
  int decisions = 5;      ///< N: decisions per plan (the horizon before any doubling).
  int max_doublings = 3;  ///< How often the horizon may be doubled when nothing is gained.
  /// Doublings taken as already made: the first horizon searched holds each decision
  /// 2^first_doubling steps, in [0, max_doublings]. first_doubling = max_doublings searches that
  /// one horizon only (coordinate descent searches each robot at the team's hold).
  int first_doubling = 0;
  /// Nodes between two looks at the clock (per thread).
  int deadline_check_interval = 256;
  /// Skip subtrees whose upper bound shows they cannot hold a better plan than the best found
  /// (problems with search tables only). The plan is the same as without it.
  bool branch_and_bound = true;
  /// Expand nodes through the problem's per-search tables when it has them (same nodes, cheaper).
  bool search_tables = true;
  /// Threads searching the tree (the subtrees below the first levels are shared out). The plan is
  /// the same for any count; with branch and bound, nodes_expanded may vary from run to run.
  int threads = 1;
};

/// A problem that can precompute, once per search, what makes its nodes cheap and bounded:
/// `SearchTables Problem::searchTables(int decisions, int hold_steps, const Deadline&) const`,
/// where
///   `bool valid()`: false if the tables were not built: too large (the search then uses
///     `Problem::expand` and no bound) or the deadline passed while building them (the search
///     then ends with status kTimeout);
///   `bool expand(const Node& parent, int depth, std::span<const int> sequences, Node* child)`:
///     the child of `parent` (at `depth`) whose robots' own option sequences are `sequences`
///     (length depth + 1, see below); must equal `Problem::expand` with that joint option,
///     bit for bit;
///   `double upperBound(const Node& node, int depth, std::span<const int> sequences)`: at least
///     the score of every full-depth leaf below `node`, -infinity if none can exist.
/// Robot i's own sequence index after d decisions is the base-|options(i)| number of its option
/// indices, the first decision most significant.
template <typename Problem>
concept HasSearchTables = requires(const Problem& problem,
                                   const typename Problem::SearchTables& tables,
                                   const typename Problem::Node& node,
                                   typename Problem::Node* child, std::span<const int> sequences,
                                   int depth, const Deadline& deadline) {
  { problem.searchTables(depth, depth, deadline) } -> std::same_as<typename Problem::SearchTables>;
  { tables.valid() } -> std::convertible_to<bool>;
  { tables.expand(node, depth, sequences, child) } -> std::convertible_to<bool>;
  { tables.upperBound(node, depth, sequences) } -> std::convertible_to<double>;
};

/// A problem that can tell cheaply that no sequence of `steps` steps observes anything, so that
/// every leaf scores exactly as the root: `bool canObserveWithin(int steps)`. A horizon that may
/// still be doubled is then skipped without a search (its plan would be discarded).
template <typename Problem>
concept HasObservationReach = requires(const Problem& problem, int steps) {
  { problem.canObserveWithin(steps) } -> std::convertible_to<bool>;
};

/// A problem with a second objective that breaks ties of the first, lexicographically:
/// `bool hasTieBreak()` (false: none, the search is the plain one) and
/// `double tieBreakScore(const Node&)` (higher is better). Among full plans whose scores are
/// equal (==, no tolerance: a tie on an objective's plateau is exact, since the blocks that set
/// it are untouched) the higher tie-break score wins; the primary objective's optimum is never
/// traded for it. With search tables it may also give
/// `double SearchTables::tieBreakUpperBound(const Node&, int depth, std::span<const int>)`: at
/// least the tie-break score of every full-depth leaf below the node (without one, no subtree
/// is pruned on the tie-break).
template <typename Problem>
concept HasTieBreak = requires(const Problem& problem, const typename Problem::Node& node) {
  { problem.hasTieBreak() } -> std::convertible_to<bool>;
  { problem.tieBreakScore(node) } -> std::convertible_to<double>;
};

template <typename Problem>
concept HasTieBreakBound = HasTieBreak<Problem> && HasSearchTables<Problem> &&
    requires(const typename Problem::SearchTables& tables, const typename Problem::Node& node,
             std::span<const int> sequences, int depth) {
  { tables.tieBreakUpperBound(node, depth, sequences) } -> std::convertible_to<double>;
};

/// A problem with a heuristic long-term reward (Section 5.4): a value of a plan's end state
/// beyond the horizon, ranked after the score and the tie-break, lexicographically:
/// `bool hasLongTermReward()` (false: none) and `double longTermReward(const Node&)` (higher is
/// better). Among full plans equal on the score and the tie-break score (==, no tolerance) the
/// higher reward wins; neither is ever traded for it, and it does not count as a gain for the
/// doubling rule (it is no information). With search tables it may also give
/// `double SearchTables::longTermRewardUpperBound(const Node&, int depth, std::span<const int>)`:
/// at least the reward of every full-depth leaf below the node (without one, no subtree is
/// pruned on the reward).
template <typename Problem>
concept HasLongTermReward = requires(const Problem& problem, const typename Problem::Node& node) {
  { problem.hasLongTermReward() } -> std::convertible_to<bool>;
  { problem.longTermReward(node) } -> std::convertible_to<double>;
};

/// A problem with a long-term reward whose search tables bound it below a node
/// (`SearchTables::longTermRewardUpperBound`, see HasLongTermReward), so branch and bound can
/// prune on it.
template <typename Problem>
concept HasLongTermRewardBound = HasLongTermReward<Problem> && HasSearchTables<Problem> &&
    requires(const typename Problem::SearchTables& tables, const typename Problem::Node& node,
             std::span<const int> sequences, int depth) {
  { tables.longTermRewardUpperBound(node, depth, sequences) } -> std::convertible_to<double>;
};

namespace tree_search_detail {
struct Candidate;
}  // namespace tree_search_detail

/// EETS over the joint options of all robots: (Nw)^(N n) sequences, searched depth first with
/// each prefix's predicted belief reused by all its children. Hard constraints prune branches
/// inside `Problem::expand`; leaves must also be `viable` (checked lazily, only for a leaf that
/// would become the best, which gives the same answer as checking every leaf). When no sequence
/// gains information, i.e. no leaf improves the objective over the root, the decision length is
/// doubled (each control held for twice as many steps) and the search repeats, up to
/// `max_doublings` times (Section 3.3.1). Ties keep the first sequence in enumeration order, so
/// results are reproducible.
///
/// Tie-break (problems with HasTieBreak and hasTieBreak()): plans are ranked lexicographically,
/// the score first, the tie-break score among plans whose scores are equal. The plan is then
/// still optimal for the score. The doubling rule reads the pair: a leaf gains if it is above
/// the root lexicographically (a higher score, or an equal score and a higher tie-break score),
/// so the horizon is doubled only when no leaf gains on either objective.
///
/// Long-term reward (problems with HasLongTermReward and hasLongTermReward()): ranked third,
/// among plans equal on the score and the tie-break score. The plan is still optimal for the
/// pair, and the doubling rule ignores the reward: the horizon doubles when no leaf gains
/// information, as without it, and the reward then ranks the plans of the longest horizon
/// searched.
///
/// Deadline: every phase looks at the clock (building the search tables, the greedy seed, every
/// `deadline_check_interval` nodes and after every viability check), and no horizon doubling
/// starts once it has passed. At the deadline the plan is the incumbent, which is always within
/// the hard constraints: the best viable full-horizon plan of the search that ran out of time,
/// else that of an earlier, shorter horizon (which gained nothing), else no plan at all (the
/// caller's safety fallback acts); status kTimeout. A prefix that may end where no escape is left
/// is never returned at the deadline.
///
/// Branch and bound (for problems with search tables, on by default) returns the same plan: an
/// incumbent is seeded by a greedy rollout, children are visited best bound first, and a subtree
/// is skipped only when its upper bound is below the incumbent's score, or equal to it with a
/// tie-break bound below the incumbent's tie-break score, or equal to both with a reward bound
/// below the incumbent's reward, or equal to all three with every leaf later in enumeration
/// order than the incumbent. With more than one thread the subtrees
/// below the first levels are shared out and the incumbent is shared; the plan is the same.
///
/// `Problem` provides: `using Node; using Control;`, `int robotCount()`,
/// `std::span<const Control> options(int robot)`, `const Node& root()`,
/// `bool expand(const Node& parent, std::span<const Control> joint, int hold_steps, Node* child)`
/// (false if a hard constraint is violated), `bool viable(const Node&)` (a leaf from which the
/// constraints can still be kept: recursive feasibility), `double score(const Node&)` (higher is
/// better); optionally search tables (HasSearchTables). All of them must be safe to call from
/// several threads at once (they are const).
template <typename Problem>
class ExhaustiveTreeSearch {
 public:
  using Node = typename Problem::Node;        ///< The problem's search node.
  using Control = typename Problem::Control;  ///< One robot's control.

  /// Throws InvalidArgument if an option is out of its range (decisions >= 1, max_doublings >= 0,
  /// first_doubling in [0, max_doublings], deadline_check_interval >= 1, threads in [1, 256]).
  explicit ExhaustiveTreeSearch(const TreeSearchOptions& options);

  /// The best plan of `options.decisions` decisions from the problem's root by exhaustive
  /// search (Section 3.3.1): each decision held 1 step, doubled (up to max_doublings times) while
  /// no leaf gains; status kExactSolution, kInfeasible, or kTimeout (the best found) once
  /// `deadline` passes.
  Plan<Control> solve(const Problem& problem, const Deadline& deadline);

  /// After solve(): true if some leaf of the last horizon searched, viable or not, scored above
  /// the root (lexicographically, with the tie-break). This is the doubling rule's test (no leaf
  /// gains: double), for callers that make the doubling decision themselves.
  bool anyLeafGained() const { return any_leaf_gained_; }

 private:
  using Candidate = tree_search_detail::Candidate;
  static constexpr bool kHasTables = HasSearchTables<Problem>;

  struct Shared;  ///< What every thread of one search shares.
  class Worker;   ///< A depth-first searcher, one per thread.

  void setUp(const Problem& problem);
  int splitDepth(bool branch_and_bound) const;
  Plan<Control> searchOnce(const Problem& problem, int hold, const Deadline& deadline,
                           bool* any_gain);
  static Plan<Control> timedOut(Plan<Control> shorter);

  TreeSearchOptions options_;
  bool any_leaf_gained_ = false;
  std::vector<std::vector<Control>> joint_options_;
  std::vector<std::vector<int>> joint_indices_;
  std::vector<int> option_counts_;
};

// Compiled once, in exhaustive_tree_search.cc.
extern template class ExhaustiveTreeSearch<GeolocationPrediction>;
extern template class ExhaustiveTreeSearch<SplamPrediction>;

}  // namespace igmpc
