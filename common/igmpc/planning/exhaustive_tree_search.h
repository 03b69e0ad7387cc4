#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "igmpc/core/error.h"
#include "igmpc/planning/plan.h"

namespace igmpc {

/// Settings of the Exhaustive Expansion Tree Search (Section 3.3.1).
struct TreeSearchOptions {
  int decisions = 5;      ///< N: decisions per plan (the horizon before any doubling).
  int max_doublings = 3;  ///< How often the horizon may be doubled when nothing is gained.
  /// Nodes between two looks at the clock.
  int deadline_check_interval = 256;
};

/// EETS over the joint options of all robots: (Nw)^(N n) sequences, searched depth first with
/// each prefix's predicted belief reused by all its children. Hard constraints prune branches
/// inside `Problem::expand`; leaves must also be `viable` (checked lazily, only for a leaf that
/// would become the best, which gives the same answer as checking every leaf). When no sequence
/// gains information, i.e. no leaf improves the objective over the root, the decision length is
/// doubled (each control held for twice as many steps) and the search repeats, up to
/// `max_doublings` times (Section 3.3.1). Ties keep the first sequence in enumeration order, so
/// results are reproducible.
///
/// `Problem` provides: `using Node; using Control;`, `int robotCount()`,
/// `std::span<const Control> options(int robot)`, `const Node& root()`,
/// `bool expand(const Node& parent, std::span<const Control> joint, int hold_steps, Node* child)`
/// (false if a hard constraint is violated), `bool viable(const Node&)` (a leaf from which the
/// constraints can still be kept: recursive feasibility), `double score(const Node&)` (higher is
/// better).
template <typename Problem>
class ExhaustiveTreeSearch {
 public:
  using Node = typename Problem::Node;
  using Control = typename Problem::Control;

  explicit ExhaustiveTreeSearch(const TreeSearchOptions& options) : options_(options) {
    if (options.decisions < 1) throw InvalidArgument("TreeSearchOptions.decisions must be >= 1");
    if (options.max_doublings < 0) {
      throw InvalidArgument("TreeSearchOptions.max_doublings must be >= 0");
    }
  }

  Plan<Control> solve(const Problem& problem, const Deadline& deadline) {
    setUp(problem);
    Plan<Control> plan;
    for (int doubling = 0, hold = 1; doubling <= options_.max_doublings; ++doubling, hold *= 2) {
      plan = searchOnce(problem, hold, deadline);
      plan.doublings = doubling;
      if (plan.gains_information || plan.status == PlannerStatus::kTimeout) break;
      if (any_gain_) break;
    }
    return plan;
  }

 private:
  void setUp(const Problem& problem) {
    const int robots = problem.robotCount();
    joint_options_.clear();
    joint_indices_.clear();
    std::vector<int> digits(robots, 0);
    while (true) {
      std::vector<Control> joint;
      for (int i = 0; i < robots; ++i) joint.push_back(problem.options(i)[digits[i]]);
      joint_options_.push_back(std::move(joint));
      joint_indices_.push_back(digits);
      int i = robots - 1;  // robot 0 varies slowest
      while (i >= 0 && ++digits[i] == static_cast<int>(problem.options(i).size())) digits[i--] = 0;
      if (i < 0) break;
    }
  }

  Plan<Control> searchOnce(const Problem& problem, int hold, const Deadline& deadline) {
    nodes_.assign(options_.decisions + 1, problem.root());
    path_.assign(options_.decisions, -1);
    best_path_.clear();
    best_depth_ = -1;
    best_score_ = -std::numeric_limits<double>::infinity();
    best_gains_ = false;
    any_gain_ = false;
    timed_out_ = false;
    nodes_expanded_ = 0;
    hold_ = hold;
    deadline_ = &deadline;
    problem_ = &problem;
    root_score_ = problem.score(problem.root());
    descend(0);

    Plan<Control> plan;
    plan.hold_steps = hold;
    plan.nodes_expanded = nodes_expanded_;
    plan.score = best_score_;
    plan.gains_information = best_gains_;
    if (timed_out_) {
      plan.status = PlannerStatus::kTimeout;
    } else if (best_depth_ == options_.decisions) {
      plan.status = PlannerStatus::kExactSolution;
    } else {
      plan.status = PlannerStatus::kInfeasible;
    }
    for (int index : best_path_) {
      plan.options.push_back(joint_indices_[index]);
      for (int s = 0; s < hold; ++s) plan.controls.push_back(joint_options_[index]);
    }
    any_gain_ = any_gain_ || best_gains_;
    return plan;
  }

  void descend(int depth) {
    const Node& parent = nodes_[depth];
    if (depth > 0) consider(depth, parent);
    if (depth == options_.decisions || timed_out_) return;
    for (std::size_t j = 0; j < joint_options_.size(); ++j) {
      if (++nodes_expanded_ % options_.deadline_check_interval == 0 && deadline_->passed()) {
        timed_out_ = true;
        return;
      }
      Node& child = nodes_[depth + 1];
      if (!problem_->expand(parent, joint_options_[j], hold_, &child)) continue;
      path_[depth] = static_cast<int>(j);
      descend(depth + 1);
      if (timed_out_) return;
    }
  }

  /// Keeps the best node among the deepest reached: viable full-depth leaves win over prefixes.
  void consider(int depth, const Node& node) {
    if (depth < best_depth_) return;
    const double score = problem_->score(node);
    const bool gains = score > root_score_;
    const bool leaf = depth == options_.decisions;
    if (leaf) any_gain_ = any_gain_ || gains;
    if (depth > best_depth_ || score > best_score_) {
      if (leaf && !problem_->viable(node)) return;
      best_depth_ = depth;
      best_score_ = score;
      best_gains_ = gains;
      best_path_.assign(path_.begin(), path_.begin() + depth);
    }
  }

  TreeSearchOptions options_;
  std::vector<std::vector<Control>> joint_options_;
  std::vector<std::vector<int>> joint_indices_;
  std::vector<Node> nodes_;
  std::vector<int> path_;
  std::vector<int> best_path_;
  int best_depth_ = -1;
  double best_score_ = 0.0;
  double root_score_ = 0.0;
  bool best_gains_ = false;
  bool any_gain_ = false;
  bool timed_out_ = false;
  std::int64_t nodes_expanded_ = 0;
  int hold_ = 1;
  const Deadline* deadline_ = nullptr;
  const Problem* problem_ = nullptr;
};

}  // namespace igmpc
