// SPDX-License-Identifier: Apache-2.0
#pragma once

// The definitions of ExhaustiveTreeSearch (exhaustive_tree_search.h). Included by
// exhaustive_tree_search.cc, which instantiates the search for the production problems, and by a
// unit that searches a problem of its own (the tests' instrumented problems); every other unit
// includes only exhaustive_tree_search.h and links to those instantiations.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <span>
#include <thread>
#include <utility>
#include <vector>

#include "igmpc/core/error.h"
#include "igmpc/planning/exhaustive_tree_search.h"

// Not API: hidden from the reference (docs/Doxyfile), which documents the declarations.
/// @cond
namespace igmpc {

namespace tree_search_detail {

struct NoTables {};

template <typename Problem>
struct TablesOf {
  using type = NoTables;
};

template <HasSearchTables Problem>
struct TablesOf<Problem> {
  using type = typename Problem::SearchTables;
};

/// A node reached by the search: deeper beats shallower (a full plan beats a prefix), then a
/// higher score, then a higher tie-break score, then a higher long-term reward (each 0 for all
/// without one, and for prefixes), then the earlier path in enumeration order (robot 0's option
/// varies slowest). This is a strict total order on the leaves, so any visiting order finds the
/// same best.
struct Candidate {
  int depth = -1;
  double score = -std::numeric_limits<double>::infinity();
  double tie = -std::numeric_limits<double>::infinity();     ///< Tie-break score.
  double reward = -std::numeric_limits<double>::infinity();  ///< Long-term reward.
  std::vector<int> path;                                     ///< Joint option index per decision.

  bool beatenBy(int other_depth, double other_score, double other_tie, double other_reward,
                std::span<const int> other_path) const {
    if (other_depth != depth) return other_depth > depth;
    if (other_score != score) return other_score > score;
    if (other_tie != tie) return other_tie > tie;
    if (other_reward != reward) return other_reward > reward;
    return std::lexicographical_compare(other_path.begin(), other_path.end(), path.begin(),
                                        path.end());
  }
  void assign(int new_depth, double new_score, double new_tie, double new_reward,
              std::span<const int> new_path) {
    depth = new_depth;
    score = new_score;
    tie = new_tie;
    reward = new_reward;
    path.assign(new_path.begin(), new_path.end());
  }
};

/// Above this many joint options a level's children are expanded again when descended into
/// rather than all kept (memory stays O(N) nodes for large teams).
constexpr int kMaxStoredChildren = 256;
/// How long branch and bound runs on one thread before the others join.
constexpr std::chrono::microseconds kHelperDelay{1000};

}  // namespace tree_search_detail

/// What every thread of one search shares.
template <typename Problem>
struct ExhaustiveTreeSearch<Problem>::Shared {
  using Tables = typename tree_search_detail::TablesOf<Problem>::type;

  const Problem* problem = nullptr;
  const Tables* tables = nullptr;  ///< Null: expand through the problem.
  const std::vector<std::vector<Control>>* joint_options = nullptr;
  const std::vector<std::vector<int>>* joint_indices = nullptr;
  std::vector<int> option_counts;
  const Deadline* deadline = nullptr;
  bool tie_break = false;  ///< The problem breaks ties of the score (HasTieBreak).
  bool reward = false;     ///< The problem ranks ties by a long-term reward.
  int decisions = 1;
  int hold = 1;
  int check_interval = 256;
  bool branch_and_bound = false;
  double root_score = 0.0;
  double root_tie = 0.0;
  // Read at every node by every thread: kept off the cache line the incumbent's writes touch.
  alignas(64) std::atomic<bool> timed_out{false};
  alignas(64) std::atomic<std::uint64_t> incumbent_version{0};
  /// The best viable full-depth leaf found by any thread.
  alignas(64) std::mutex mutex;
  Candidate incumbent;
};

/// A depth-first searcher with its own preallocated stack of nodes. Cache-line aligned, and
/// built on the thread that uses it (its own malloc arena), so no two threads write one line.
template <typename Problem>
class alignas(64) ExhaustiveTreeSearch<Problem>::Worker {
 public:
  explicit Worker(Shared& shared) : shared_(shared) {
    const int decisions = shared.decisions;
    const int joints = static_cast<int>(shared.joint_options->size());
    const int robots = static_cast<int>(shared.option_counts.size());
    stack_.assign(decisions + 1, shared.problem->root());
    leaf_ = shared.problem->root();
    path_.assign(decisions, 0);
    sequences_.assign((decisions + 1) * robots, 0);
    entries_.resize(decisions);
    for (auto& entries : entries_) entries.reserve(joints);
    store_children_ = shared.branch_and_bound && joints <= tree_search_detail::kMaxStoredChildren;
    if (store_children_) {
      children_.resize(decisions + 1);
      for (int depth = 1; depth < decisions; ++depth) {
        children_[depth].assign(joints, shared.problem->root());
      }
    }
  }

  std::int64_t nodesExpanded() const { return nodes_expanded_; }
  bool anyGain() const { return any_gain_; }
  const Candidate& bestPrefix() const { return best_prefix_; }

  /// Searches below `node`, which sits at `depth` with the given path and robot sequences.
  void searchBelow(const Node& node, int depth, std::span<const int> path,
                   std::span<const int> sequences) {
    std::copy(path.begin(), path.end(), path_.begin());
    if (shared_.tables != nullptr) {
      std::copy(sequences.begin(), sequences.end(), sequenceAt(depth).begin());
    }
    descend(depth, node);
  }

  /// Greedy rollout from the root: the best-scoring child at every depth; every viable leaf
  /// among the last children can become the incumbent.
  void greedy() {
    const Node* parent = &shared_.problem->root();
    const int joints = static_cast<int>(shared_.joint_options->size());
    for (int depth = 0; depth < shared_.decisions; ++depth) {
      const bool last = depth + 1 == shared_.decisions;
      int chosen = -1;
      double chosen_score = 0.0;
      double chosen_tie = 0.0;
      double chosen_reward = 0.0;
      for (int j = 0; j < joints; ++j) {
        if (!tick()) return;
        if (!expandChild(*parent, depth, j, &leaf_)) continue;
        path_[depth] = j;
        const double score = shared_.problem->score(leaf_);
        if (last) {
          considerLeaf(leaf_, score);
          continue;
        }
        const double tie = tieOf(leaf_);
        const double reward = rewardOf(leaf_);
        if (chosen < 0 || score > chosen_score ||
            (score == chosen_score &&
             (tie > chosen_tie || (tie == chosen_tie && reward > chosen_reward)))) {
          chosen = j;
          chosen_score = score;
          chosen_tie = tie;
          chosen_reward = reward;
        }
      }
      if (last || chosen < 0) return;
      expandChild(*parent, depth, chosen, &stack_[depth + 1]);
      path_[depth] = chosen;
      parent = &stack_[depth + 1];
    }
  }

  /// Expands every child of the nodes in `frontier` (all at `depth`), in enumeration order,
  /// considering each; returns the feasible children that are not leaves.
  struct Task {
    Node node;
    std::vector<int> path;
    std::vector<int> sequences;
    double bound = std::numeric_limits<double>::infinity();
    double tie_bound = std::numeric_limits<double>::infinity();
    double reward_bound = std::numeric_limits<double>::infinity();
  };
  std::vector<Task> expandFrontier(const std::vector<Task>& frontier, int depth) {
    std::vector<Task> next;
    const int joints = static_cast<int>(shared_.joint_options->size());
    for (const Task& task : frontier) {
      std::copy(task.path.begin(), task.path.end(), path_.begin());
      if (shared_.tables != nullptr) {
        std::copy(task.sequences.begin(), task.sequences.end(), sequenceAt(depth).begin());
      }
      for (int j = 0; j < joints; ++j) {
        if (!tick()) return next;
        if (!expandChild(task.node, depth, j, &leaf_)) continue;
        path_[depth] = j;
        if (depth + 1 == shared_.decisions) {
          considerLeaf(leaf_, shared_.problem->score(leaf_));
          continue;
        }
        considerPrefix(depth + 1, leaf_);
        Task child{leaf_, std::vector<int>(path_.begin(), path_.begin() + depth + 1), {}, 0.0, 0.0,
                   0.0};
        if (shared_.tables != nullptr) {
          const std::span<const int> sequences = sequenceAt(depth + 1);
          child.sequences.assign(sequences.begin(), sequences.end());
          if (shared_.branch_and_bound) {
            if constexpr (kHasTables) {
              child.bound = shared_.tables->upperBound(leaf_, depth + 1, sequences);
              child.tie_bound = tieBound(leaf_, depth + 1, sequences);
              child.reward_bound = rewardBound(leaf_, depth + 1, sequences);
            }
          }
        }
        next.push_back(std::move(child));
      }
    }
    return next;
  }

  /// True if nothing below a node at `depth` with path path_[0..depth), `bound`, `tie_bound`
  /// and `reward_bound` can beat the incumbent (lexicographically: score, tie-break, reward,
  /// path).
  bool prunable(double bound, double tie_bound, double reward_bound, int depth) {
    refreshIncumbent();
    if (incumbent_.depth != shared_.decisions) return false;
    if (bound != incumbent_.score) return bound < incumbent_.score;
    if (tie_bound != incumbent_.tie) return tie_bound < incumbent_.tie;
    if (reward_bound != incumbent_.reward) return reward_bound < incumbent_.reward;
    return std::lexicographical_compare(incumbent_.path.begin(), incumbent_.path.begin() + depth,
                                        path_.begin(), path_.begin() + depth);
  }
  double incumbentScore() const { return incumbent_.score; }
  std::span<int> path() { return path_; }

 private:
  struct Entry {
    double bound;
    double tie_bound;
    double reward_bound;
    int joint;
  };

  /// The tie-break score of `node`; 0 without a tie-break (every plan ties on it).
  double tieOf(const Node& node) const {
    if constexpr (HasTieBreak<Problem>) {
      if (shared_.tie_break) return shared_.problem->tieBreakScore(node);
    }
    return 0.0;
  }

  /// At least the tie-break score of every leaf below `node`; 0 without a tie-break.
  double tieBound(const Node& node, int depth, std::span<const int> sequences) const {
    if (!shared_.tie_break) return 0.0;
    if constexpr (HasTieBreakBound<Problem>) {
      return shared_.tables->tieBreakUpperBound(node, depth, sequences);
    }
    return std::numeric_limits<double>::infinity();
  }

  /// The long-term reward of `node`; 0 without one (every plan ties on it).
  double rewardOf(const Node& node) const {
    if constexpr (HasLongTermReward<Problem>) {
      if (shared_.reward) return shared_.problem->longTermReward(node);
    }
    return 0.0;
  }

  /// At least the long-term reward of every leaf below `node`; 0 without one.
  double rewardBound(const Node& node, int depth, std::span<const int> sequences) const {
    if (!shared_.reward) return 0.0;
    if constexpr (HasLongTermRewardBound<Problem>) {
      return shared_.tables->longTermRewardUpperBound(node, depth, sequences);
    }
    return std::numeric_limits<double>::infinity();
  }

  std::span<int> sequenceAt(int depth) {
    const std::size_t robots = shared_.option_counts.size();
    return std::span<int>(sequences_).subspan(depth * robots, robots);
  }

  bool tick() {
    if (++nodes_expanded_ % shared_.check_interval == 0 && shared_.deadline->passed()) {
      shared_.timed_out.store(true, std::memory_order_relaxed);
    }
    return !shared_.timed_out.load(std::memory_order_relaxed);
  }

  /// The child of `parent` (at `depth`) under joint option `joint`; sets the child's robot
  /// sequences when the search uses tables.
  bool expandChild(const Node& parent, int depth, int joint, Node* child) {
    if constexpr (kHasTables) {
      if (shared_.tables != nullptr) {
        const std::span<int> from = sequenceAt(depth);
        const std::span<int> to = sequenceAt(depth + 1);
        const std::vector<int>& digits = (*shared_.joint_indices)[joint];
        for (std::size_t i = 0; i < to.size(); ++i) {
          to[i] = from[i] * shared_.option_counts[i] + digits[i];
        }
        return shared_.tables->expand(parent, depth, to, child);
      }
    }
    return shared_.problem->expand(parent, (*shared_.joint_options)[joint], shared_.hold, child);
  }

  void descend(int depth, const Node& parent) {
    const int joints = static_cast<int>(shared_.joint_options->size());
    if (depth + 1 == shared_.decisions) {
      for (int j = 0; j < joints; ++j) {
        if (!tick()) return;
        if (!expandChild(parent, depth, j, &leaf_)) continue;
        path_[depth] = j;
        considerLeaf(leaf_, shared_.problem->score(leaf_));
      }
      return;
    }
    Node& next = stack_[depth + 1];
    if (!shared_.branch_and_bound) {
      for (int j = 0; j < joints; ++j) {
        if (!tick()) return;
        if (!expandChild(parent, depth, j, &next)) continue;
        path_[depth] = j;
        considerPrefix(depth + 1, next);
        descend(depth + 1, next);
        if (shared_.timed_out.load(std::memory_order_relaxed)) return;
      }
      return;
    }
    std::vector<Entry>& entries = entries_[depth];
    entries.clear();
    for (int j = 0; j < joints; ++j) {
      if (!tick()) return;
      Node& child = store_children_ ? children_[depth + 1][j] : next;
      if (!expandChild(parent, depth, j, &child)) continue;
      path_[depth] = j;
      considerPrefix(depth + 1, child);
      if constexpr (kHasTables) {
        const std::span<const int> sequences = sequenceAt(depth + 1);
        entries.push_back({shared_.tables->upperBound(child, depth + 1, sequences),
                           tieBound(child, depth + 1, sequences),
                           rewardBound(child, depth + 1, sequences), j});
      }
    }
    std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
      if (a.bound != b.bound) return a.bound > b.bound;
      if (a.tie_bound != b.tie_bound) return a.tie_bound > b.tie_bound;
      return a.reward_bound > b.reward_bound;
    });
    for (const Entry& entry : entries) {
      path_[depth] = entry.joint;
      if (prunable(entry.bound, entry.tie_bound, entry.reward_bound, depth + 1)) {
        if (entry.bound < incumbent_.score) return;  // the rest are bounded lower still
        continue;
      }
      if (store_children_) {
        setSequences(depth, entry.joint);
        descend(depth + 1, children_[depth + 1][entry.joint]);
      } else {
        expandChild(parent, depth, entry.joint, &next);  // again, uncounted
        descend(depth + 1, next);
      }
      if (shared_.timed_out.load(std::memory_order_relaxed)) return;
    }
  }

  void setSequences(int depth, int joint) {
    if (shared_.tables == nullptr) return;
    const std::span<int> from = sequenceAt(depth);
    const std::span<int> to = sequenceAt(depth + 1);
    const std::vector<int>& digits = (*shared_.joint_indices)[joint];
    for (std::size_t i = 0; i < to.size(); ++i) {
      to[i] = from[i] * shared_.option_counts[i] + digits[i];
    }
  }

  /// Prefixes matter only while no full-depth plan exists (the infeasible case); they are
  /// ranked on the score alone (tie-break and reward 0).
  void considerPrefix(int depth, const Node& node) {
    if (incumbent_.depth == shared_.decisions) return;
    const double score = shared_.problem->score(node);
    const std::span<const int> path(path_.data(), depth);
    if (best_prefix_.beatenBy(depth, score, 0.0, 0.0, path)) {
      best_prefix_.assign(depth, score, 0.0, 0.0, path);
    }
  }

  void considerLeaf(const Node& leaf, double score) {
    refreshIncumbent();
    // The tie-break score only where it can matter: at the incumbent's score or above, or at
    // the root's (the doubling rule).
    const double tie =
        shared_.tie_break && (score >= incumbent_.score || score == shared_.root_score)
            ? tieOf(leaf)
            : 0.0;
    if (score > shared_.root_score ||
        (shared_.tie_break && score == shared_.root_score && tie > shared_.root_tie)) {
      any_gain_ = true;
    }
    // The reward only where it can decide: at or above the incumbent on (score, tie-break).
    // A leaf below it there is beaten before the reward is read.
    const double reward = shared_.reward && (score > incumbent_.score ||
                                             (score == incumbent_.score && tie >= incumbent_.tie))
                              ? rewardOf(leaf)
                              : 0.0;
    const int depth = shared_.decisions;
    if (!incumbent_.beatenBy(depth, score, tie, reward, path_)) return;
    const bool viable = shared_.problem->viable(leaf);
    // A viability check costs far more than a node: look at the clock after each.
    if (shared_.deadline->passed()) shared_.timed_out.store(true, std::memory_order_relaxed);
    if (!viable) return;
    std::lock_guard<std::mutex> lock(shared_.mutex);
    if (shared_.incumbent.beatenBy(depth, score, tie, reward, path_)) {
      shared_.incumbent.assign(depth, score, tie, reward, path_);
      shared_.incumbent_version.fetch_add(1, std::memory_order_release);
    }
    incumbent_ = shared_.incumbent;
    incumbent_version_ = shared_.incumbent_version.load(std::memory_order_relaxed);
  }

  void refreshIncumbent() {
    const std::uint64_t version = shared_.incumbent_version.load(std::memory_order_acquire);
    if (version == incumbent_version_) return;
    std::lock_guard<std::mutex> lock(shared_.mutex);
    incumbent_ = shared_.incumbent;
    incumbent_version_ = shared_.incumbent_version.load(std::memory_order_relaxed);
  }

  Shared& shared_;
  std::vector<Node> stack_;
  std::vector<std::vector<Node>> children_;  ///< Per depth, every child (branch and bound).
  Node leaf_;
  std::vector<int> path_;
  std::vector<int> sequences_;  ///< Per depth, one sequence index per robot.
  std::vector<std::vector<Entry>> entries_;
  bool store_children_ = false;
  Candidate incumbent_;  ///< This thread's copy of the shared incumbent.
  std::uint64_t incumbent_version_ = 0;
  Candidate best_prefix_;
  bool any_gain_ = false;
  std::int64_t nodes_expanded_ = 0;
};

template <typename Problem>
ExhaustiveTreeSearch<Problem>::ExhaustiveTreeSearch(const TreeSearchOptions& options)
    : options_(options) {
  if (options.decisions < 1) throw InvalidArgument("TreeSearchOptions.decisions must be >= 1");
  if (options.max_doublings < 0) {
    throw InvalidArgument("TreeSearchOptions.max_doublings must be >= 0");
  }
  if (options.first_doubling < 0 || options.first_doubling > options.max_doublings) {
    throw InvalidArgument("TreeSearchOptions.first_doubling must be in [0, max_doublings]");
  }
  if (options.deadline_check_interval < 1) {
    throw InvalidArgument("TreeSearchOptions.deadline_check_interval must be >= 1");
  }
  if (options.threads < 1 || options.threads > 256) {
    throw InvalidArgument("TreeSearchOptions.threads must be in [1, 256]");
  }
}

template <typename Problem>
auto ExhaustiveTreeSearch<Problem>::solve(const Problem& problem, const Deadline& deadline)
    -> Plan<Control> {
  setUp(problem);
  Plan<Control> plan;
  any_leaf_gained_ = false;
  for (int doubling = options_.first_doubling, hold = 1 << options_.first_doubling;
       doubling <= options_.max_doublings; ++doubling, hold *= 2) {
    if constexpr (HasObservationReach<Problem>) {
      if (doubling < options_.max_doublings &&
          !problem.canObserveWithin(options_.decisions * hold)) {
        continue;  // nothing can be gained: this horizon would be doubled anyway
      }
    }
    if (deadline.passed()) return timedOut(std::move(plan));
    bool any_gain = false;
    Plan<Control> searched = searchOnce(problem, hold, deadline, &any_gain);
    searched.doublings = doubling;
    any_leaf_gained_ = any_gain;
    if (searched.status == PlannerStatus::kTimeout) {
      // The incumbent of this horizon if it has one, else the shorter horizon's full plan.
      if (!searched.empty()) return searched;
      Plan<Control> shorter = timedOut(std::move(plan));
      shorter.nodes_expanded = searched.nodes_expanded;
      return shorter;
    }
    plan = std::move(searched);
    if (plan.gains_information || any_gain) break;
  }
  return plan;
}

template <typename Problem>
void ExhaustiveTreeSearch<Problem>::setUp(const Problem& problem) {
  const int robots = problem.robotCount();
  joint_options_.clear();
  joint_indices_.clear();
  option_counts_.assign(robots, 0);
  for (int i = 0; i < robots; ++i) {
    option_counts_[i] = static_cast<int>(problem.options(i).size());
    if (option_counts_[i] < 1)
      throw InvalidArgument("ExhaustiveTreeSearch: a robot has no options");
  }
  std::vector<int> digits(robots, 0);
  while (true) {
    std::vector<Control> joint;
    for (int i = 0; i < robots; ++i) joint.push_back(problem.options(i)[digits[i]]);
    joint_options_.push_back(std::move(joint));
    joint_indices_.push_back(digits);
    int i = robots - 1;  // robot 0 varies slowest
    while (i >= 0 && ++digits[i] == option_counts_[i]) digits[i--] = 0;
    if (i < 0) break;
  }
}

/// Depth of the levels expanded before the threads start: enough subtrees for an even share
/// of a plain tree; fewer for branch and bound, whose subtrees are uneven anyway and whose
/// first levels are best searched best-first.
template <typename Problem>
int ExhaustiveTreeSearch<Problem>::splitDepth(bool branch_and_bound) const {
  if (options_.threads == 1) return branch_and_bound ? 1 : 0;
  const double joints = static_cast<double>(joint_options_.size());
  const double wanted = (branch_and_bound ? 4.0 : 8.0) * options_.threads;
  int depth = 1;
  double subtrees = joints;
  while (depth < options_.decisions && subtrees < wanted && subtrees * joints <= 4096.0) {
    subtrees *= joints;
    ++depth;
  }
  return std::min(depth, options_.decisions);
}

template <typename Problem>
auto ExhaustiveTreeSearch<Problem>::searchOnce(const Problem& problem, int hold,
                                               const Deadline& deadline, bool* any_gain)
    -> Plan<Control> {
  const Clock::time_point search_started = Clock::now();
  typename Shared::Tables tables;
  Shared shared;
  shared.problem = &problem;
  shared.joint_options = &joint_options_;
  shared.joint_indices = &joint_indices_;
  shared.option_counts = option_counts_;
  shared.deadline = &deadline;
  shared.decisions = options_.decisions;
  shared.hold = hold;
  shared.check_interval = options_.deadline_check_interval;
  if constexpr (kHasTables) {
    if (options_.search_tables || options_.branch_and_bound) {
      tables = problem.searchTables(options_.decisions, hold, deadline);
      if (tables.valid()) {
        shared.tables = &tables;
        shared.branch_and_bound = options_.branch_and_bound;
      } else if (deadline.passed()) {
        Plan<Control> plan;  // out of time before a single node: no incumbent
        plan.hold_steps = hold;
        plan.status = PlannerStatus::kTimeout;
        *any_gain = false;
        return plan;
      }
    }
  }
  shared.root_score = problem.score(problem.root());
  if constexpr (HasTieBreak<Problem>) {
    shared.tie_break = problem.hasTieBreak();
    if (shared.tie_break) shared.root_tie = problem.tieBreakScore(problem.root());
  }
  if constexpr (HasLongTermReward<Problem>) shared.reward = problem.hasLongTermReward();

  std::vector<std::unique_ptr<Worker>> workers;
  workers.push_back(std::make_unique<Worker>(shared));
  Worker& main = *workers.front();
  if (shared.branch_and_bound) main.greedy();

  const int split = splitDepth(shared.branch_and_bound);
  if (split == 0) {
    main.searchBelow(problem.root(), 0, {}, std::vector<int>(option_counts_.size(), 0));
  } else {
    using Task = typename Worker::Task;
    std::vector<Task> tasks{{problem.root(),
                             {},
                             std::vector<int>(option_counts_.size(), 0),
                             std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::infinity()}};
    for (int depth = 0; depth < split && !shared.timed_out; ++depth) {
      tasks = main.expandFrontier(tasks, depth);
    }
    if (shared.branch_and_bound) {
      std::stable_sort(tasks.begin(), tasks.end(),
                       [](const Task& a, const Task& b) { return a.bound > b.bound; });
    }
    std::atomic<std::size_t> next_task{0};
    // Takes the next subtree; false when none is left.
    auto runTask = [&](Worker& worker) {
      const std::size_t index = next_task.fetch_add(1);
      if (index >= tasks.size()) return false;
      const Task& task = tasks[index];
      if (shared.branch_and_bound) {
        std::copy(task.path.begin(), task.path.end(), worker.path().begin());
        if (worker.prunable(task.bound, task.tie_bound, task.reward_bound, split)) return true;
      }
      worker.searchBelow(task.node, split, task.path, task.sequences);
      return true;
    };
    auto work = [&](Worker& worker) {
      while (!shared.timed_out.load(std::memory_order_relaxed) && runTask(worker)) {
      }
    };
    const int helpers = std::min<int>(options_.threads - 1, static_cast<int>(tasks.size()));
    workers.resize(1 + helpers);
    std::vector<std::exception_ptr> errors(helpers + 1);
    std::vector<std::thread> threads;
    auto startHelpers = [&] {
      for (int t = 1; t <= helpers; ++t) {
        threads.emplace_back([&, t] {
          try {
            workers[t] = std::make_unique<Worker>(shared);
            work(*workers[t]);
          } catch (...) {
            errors[t] = std::current_exception();
            shared.timed_out = true;
          }
        });
      }
    };
    // A plain tree is large: share it out at once. Branch and bound often ends within a few
    // subtrees; helpers join only if it is still running after kHelperDelay.
    if (!shared.branch_and_bound) startHelpers();
    try {
      while (!shared.timed_out.load(std::memory_order_relaxed)) {
        if (threads.empty() && helpers > 0 && next_task.load() < tasks.size() &&
            Clock::now() - search_started > tree_search_detail::kHelperDelay) {
          startHelpers();
        }
        if (!runTask(main)) break;
      }
    } catch (...) {
      errors[0] = std::current_exception();
      shared.timed_out = true;
    }
    for (std::thread& thread : threads) thread.join();
    for (const std::exception_ptr& error : errors) {
      if (error) std::rethrow_exception(error);
    }
  }

  Candidate best = shared.incumbent;
  Plan<Control> plan;
  plan.hold_steps = hold;
  *any_gain = false;
  for (const std::unique_ptr<Worker>& worker : workers) {
    if (!worker) continue;  // a helper that never started
    plan.nodes_expanded += worker->nodesExpanded();
    *any_gain = *any_gain || worker->anyGain();
    const Candidate& prefix = worker->bestPrefix();
    // At the deadline only a viable full-horizon incumbent is a plan: a prefix is kept only
    // when the whole tree was searched and none exists (kInfeasible).
    if (!shared.timed_out && prefix.depth >= 0 &&
        best.beatenBy(prefix.depth, prefix.score, prefix.tie, prefix.reward, prefix.path)) {
      best = prefix;
    }
  }
  plan.score = best.score;
  // Prefixes carry no tie-break score (they are ranked on the score alone).
  const bool full_tie_break = shared.tie_break && best.depth == options_.decisions;
  if (full_tie_break) plan.tie_break_score = best.tie;
  if (shared.reward && best.depth == options_.decisions) plan.long_term_reward = best.reward;
  plan.gains_information =
      best.depth >= 1 &&
      (best.score > shared.root_score ||
       (full_tie_break && best.score == shared.root_score && best.tie > shared.root_tie));
  if (shared.timed_out) {
    plan.status = PlannerStatus::kTimeout;
  } else if (best.depth == options_.decisions) {
    plan.status = PlannerStatus::kExactSolution;
  } else {
    plan.status = PlannerStatus::kInfeasible;
  }
  for (int index : best.path) {
    plan.options.push_back(joint_indices_[index]);
    for (int s = 0; s < hold; ++s) plan.controls.push_back(joint_options_[index]);
  }
  *any_gain = *any_gain || plan.gains_information;
  return plan;
}

/// The plan at a deadline reached before or between searches: `shorter` if it is the full plan
/// of a shorter horizon, else nothing (a prefix may end where no escape is left), marked
/// kTimeout.
template <typename Problem>
auto ExhaustiveTreeSearch<Problem>::timedOut(Plan<Control> shorter) -> Plan<Control> {
  if (shorter.status != PlannerStatus::kExactSolution) shorter = Plan<Control>();
  shorter.status = PlannerStatus::kTimeout;
  return shorter;
}

}  // namespace igmpc
/// @endcond
