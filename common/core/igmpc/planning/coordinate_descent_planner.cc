// SPDX-License-Identifier: Apache-2.0
#include "igmpc/planning/coordinate_descent_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "igmpc/core/error.h"
#include "igmpc/planning/exhaustive_tree_search.h"

namespace igmpc {
namespace {

using Sequence = std::vector<int>;                 ///< One robot's option index per decision.
using Information = std::vector<Eigen::Matrix3d>;  ///< Per target, in belief order.
using Block = std::vector<int>;                    ///< Robots searched jointly, ascending.

/// Time kept in hand at the deadline beyond the measured cost of assembling the plan: at least
/// kMinimumMargin [s], or this fraction of the whole budget if larger. It covers the clock checks
/// every 16 nodes, a viability check in flight and, mostly, the scheduler: on a shared machine a
/// thread is preempted for one time slice, a few milliseconds, now and then.
constexpr double kMinimumMargin = 1e-3;
constexpr double kBudgetMargin = 0.005;

/// The robots of `block` alone, with `information` as every target's prior: their EETS then
/// scores each of their joint sequences by `objective` of the whole team.
GeolocationPrediction blockProblem(const GeolocationPrediction& joint, const Block& block,
                                   const Information& information, const Objective& objective) {
  std::vector<TargetBelief> targets(information.size());
  for (std::size_t j = 0; j < targets.size(); ++j) {
    targets[j].id = TargetId(static_cast<int>(j));
    targets[j].estimate = joint.estimates()[j];
    targets[j].information = information[j];
  }
  std::vector<PlanningUav> uavs;
  std::vector<UavPose> poses;
  for (int robot : block) {
    uavs.push_back(joint.uavs()[robot]);
    poses.push_back(joint.root().poses[robot]);
  }
  return GeolocationPrediction(std::move(uavs), std::move(poses),
                               GeolocationBelief(std::move(targets)), joint.safeRegion(), objective,
                               joint.stepSeconds(), joint.arcSamples());
}

/// Every block of `size` robots out of `robots`, in lexicographic order.
std::vector<Block> blocksOf(int robots, int size) {
  std::vector<Block> blocks;
  Block block(size);
  for (int k = 0; k < size; ++k) block[k] = k;
  while (true) {
    blocks.push_back(block);
    int k = size - 1;
    while (k >= 0 && block[k] == robots - size + k) --k;
    if (k < 0) break;
    ++block[k];
    for (int l = k + 1; l < size; ++l) block[l] = block[l - 1] + 1;
  }
  return blocks;
}

/// One coordinate-descent search at one decision hold.
class Descent {
 public:
  Descent(const GeolocationPrediction& joint, const CoordinateDescentOptions& options, int doubling)
      : joint_(joint),
        options_(options),
        doubling_(doubling),
        hold_(1 << doubling),
        robots_(joint.robotCount()),
        sequences_(robots_),
        contributions_(robots_),
        tie_break_(options.tie_break && hasPlateaus(joint.objective())),
        tie_break_objective_(Measure::kLogDeterminant, MatrixKind::kInformation) {
    const Information zero(joint.targetCount(), Eigen::Matrix3d::Zero());
    for (int i = 0; i < robots_; ++i) {
      alone_.push_back(blockProblem(joint, {i}, zero, joint.objective()));
    }
  }

  /// Seeds every robot (shifted previous plan, else its best given the robots seeded before it);
  /// false if some robot has no sequence of the full horizon.
  bool seed(const Plan<double>* previous) {
    for (int i = 0; i < robots_; ++i) {
      std::optional<Sequence> shifted = shiftedSequence(previous, i);
      if (shifted && valid(i, *shifted)) {
        assign({i}, {std::move(*shifted)});
        ++seeded_robots_;
      }
    }
    for (int i = 0; i < robots_; ++i) {
      if (sequences_[i]) continue;
      // Unbounded on purpose: a plan within every constraint must exist at the deadline.
      const GeolocationPrediction problem = primaryProblem({i});
      const Plan<double> best = search(problem, Deadline::never(), true);
      if (!complete(best)) return false;
      std::vector<Sequence> chosen = sequencesOf(best);
      if (tie_break_ && !best.gains_information) {
        // Nothing this robot does alone moves the objective: take the sequence that gathers
        // the most information (log det) instead, so that the robots after it can.
        const Plan<double> gathering = search(tieBreakProblem({i}), Deadline::never(), false);
        if (complete(gathering) && scoreOf(problem, sequencesOf(gathering)) >= best.score) {
          chosen = sequencesOf(gathering);
        }
      }
      assign({i}, chosen);
    }
    const Clock::time_point start = Clock::now();
    objective_by_round_.push_back(jointValue());
    finishing_seconds_ = std::chrono::duration<double>(Clock::now() - start).count();
    return true;
  }

  /// Improvement rounds until a round of the largest blocks changes nothing, the deadline or
  /// max_rounds. A round gives every block of the current size one search; the size grows when
  /// a round changes nothing and falls back to single robots when a larger block moved.
  CoordinateDescentStatus improve(const Deadline& deadline, double budget_seconds) {
    const int largest = std::min(options_.max_block_robots, robots_);
    // By the deadline: the searches stop early enough to assemble the plan in time, and a block
    // search starts only with time for its set-up (flying each robot's own tree, about what a
    // whole single-robot search costs); after that the search looks at the clock every 16 nodes.
    const Deadline searches = deadline.earlier(
        2.0 * finishing_seconds_ + std::max(kMinimumMargin, kBudgetMargin * budget_seconds));
    int size = 1;
    for (int round = 0; round < options_.max_rounds; ++round) {
      bool changed = false;
      for (const Block& block : blocksOf(robots_, size)) {
        if (searches.secondsLeft() < size * fastest_single_search_) {
          return CoordinateDescentStatus::kDeadline;
        }
        bool timed_out = false;
        changed = improveBlock(block, searches, &timed_out) || changed;
        if (timed_out) return CoordinateDescentStatus::kDeadline;
      }
      ++rounds_;
      objective_by_round_.push_back(jointValue());
      if (changed) {
        size = 1;
      } else if (size < largest) {
        ++size;
      } else {
        return CoordinateDescentStatus::kConverged;
      }
    }
    return CoordinateDescentStatus::kRoundLimit;
  }

  /// The team's plan from the current sequences, scored by rolling it out jointly.
  Plan<double> plan() const {
    Plan<double> plan;
    plan.hold_steps = hold_;
    plan.doublings = doubling_;
    plan.nodes_expanded = nodes_expanded_;
    for (int t = 0; t < options_.decisions; ++t) {
      std::vector<int> joint_option(robots_);
      std::vector<double> joint_control(robots_);
      for (int i = 0; i < robots_; ++i) {
        joint_option[i] = (*sequences_[i])[t];
        joint_control[i] = joint_.options(i)[joint_option[i]];
      }
      plan.options.push_back(joint_option);
      for (int s = 0; s < hold_; ++s) plan.controls.push_back(joint_control);
    }
    const std::optional<GeolocationPrediction::Node> leaf = joint_.rollout(plan.controls);
    // Each UAV's sequence is feasible and viable alone, and the constraints bind each UAV alone.
    if (!leaf || !joint_.viable(*leaf)) {
      throw std::logic_error("CoordinateDescentPlanner: a team plan broke a hard constraint");
    }
    plan.score = joint_.score(*leaf);
    plan.gains_information = plan.score > joint_.score(joint_.root());
    return plan;
  }

  bool anyLeafGained() const { return any_leaf_gained_; }
  /// Wall time of the searches so far [s]; after seed(), what seeding cost.
  double searchSeconds() const { return search_seconds_; }
  /// Time to assemble and score the team's plan [s], measured once after the seed.
  double finishingSeconds() const { return finishing_seconds_; }
  int rounds() const { return rounds_; }
  int seededRobots() const { return seeded_robots_; }
  std::int64_t nodesExpanded() const { return nodes_expanded_; }
  const std::vector<double>& objectiveByRound() const { return objective_by_round_; }

 private:
  /// One search of `block` with the other robots held fixed; true if its sequences changed.
  bool improveBlock(const Block& block, const Deadline& deadline, bool* timed_out) {
    const GeolocationPrediction problem = primaryProblem(block);
    const std::vector<Sequence> current = currentSequences(block);
    const double current_score = scoreOf(problem, current);
    const Plan<double> best = search(problem, deadline, true);
    *timed_out = best.status == PlannerStatus::kTimeout;
    if (complete(best) && improves(best.score, current_score)) {
      assign(block, sequencesOf(best));
      return true;
    }
    // Single robots only: over a pair's Nw^(2N) sequences the log det bound prunes little, so a
    // tie-break search of a pair costs about ten plain ones, for little more information.
    if (!tie_break_ || *timed_out || block.size() > 1) return false;
    if (deadline.secondsLeft() < static_cast<double>(block.size()) * fastest_single_search_) {
      *timed_out = true;  // no time to set up another search
      return false;
    }
    // On a plateau of the objective: more information, the objective no lower. The pair
    // (objective, log det) only ever rises, so this cannot cycle either.
    const GeolocationPrediction gathering_problem = tieBreakProblem(block);
    const Plan<double> gathering = search(gathering_problem, deadline, false);
    *timed_out = gathering.status == PlannerStatus::kTimeout;
    if (complete(gathering) && scoreOf(problem, sequencesOf(gathering)) >= current_score &&
        improves(gathering.score, scoreOf(gathering_problem, current))) {
      assign(block, sequencesOf(gathering));
      return true;
    }
    return false;
  }

  /// Robot i's part of `previous` after its first step: decision t takes the step 1 + t * hold
  /// (the last step where the plan ends). Nothing if the plan is for another team or its roll is
  /// not one of the robot's options (a refined plan).
  std::optional<Sequence> shiftedSequence(const Plan<double>* previous, int i) const {
    if (previous == nullptr || previous->controls.empty()) return std::nullopt;
    const std::span<const double> options = joint_.options(i);
    const int steps = static_cast<int>(previous->controls.size());
    Sequence sequence;
    for (int t = 0; t < options_.decisions; ++t) {
      const std::vector<double>& joint = previous->controls[std::min(1 + t * hold_, steps - 1)];
      if (static_cast<int>(joint.size()) != robots_) return std::nullopt;
      int option = -1;
      for (std::size_t c = 0; c < options.size() && option < 0; ++c) {
        if (options[c] == joint[i]) option = static_cast<int>(c);
      }
      if (option < 0) return std::nullopt;
      sequence.push_back(option);
    }
    return sequence;
  }

  /// Per step, the rolls of the block's robots flying `sequences` (one per robot of the block).
  std::vector<std::vector<double>> controls(const Block& block,
                                            const std::vector<Sequence>& sequences) const {
    std::vector<std::vector<double>> steps;
    for (int t = 0; t < options_.decisions; ++t) {
      std::vector<double> rolls;
      for (std::size_t k = 0; k < block.size(); ++k) {
        rolls.push_back(joint_.options(block[k])[sequences[k][t]]);
      }
      for (int s = 0; s < hold_; ++s) steps.push_back(rolls);
    }
    return steps;
  }

  /// Feasible and viable for robot i alone (so for the team: the constraints bind each alone).
  bool valid(int i, const Sequence& sequence) const {
    const std::optional<GeolocationPrediction::Node> leaf =
        alone_[i].rollout(controls({i}, {sequence}));
    return leaf && alone_[i].viable(*leaf);
  }

  void assign(const Block& block, const std::vector<Sequence>& sequences) {
    for (std::size_t k = 0; k < block.size(); ++k) {
      const int i = block[k];
      contributions_[i] = alone_[i].rollout(controls({i}, {sequences[k]}))->information;
      sequences_[i] = sequences[k];
    }
  }

  std::vector<Sequence> currentSequences(const Block& block) const {
    std::vector<Sequence> sequences;
    for (int i : block) sequences.push_back(*sequences_[i]);
    return sequences;
  }

  /// The prior plus what every robot outside the block with a sequence is predicted to add.
  Information othersInformation(const Block& block) const {
    Information information = joint_.root().information;
    for (int other = 0; other < robots_; ++other) {
      if (!sequences_[other] || std::find(block.begin(), block.end(), other) != block.end()) {
        continue;
      }
      for (std::size_t j = 0; j < information.size(); ++j) {
        information[j] += contributions_[other][j];
      }
    }
    return information;
  }

  /// The block with the others' current sequences held fixed, scored by the team's objective.
  GeolocationPrediction primaryProblem(const Block& block) const {
    return blockProblem(joint_, block, othersInformation(block), joint_.objective());
  }
  /// The same scored by log det of the information: the tie-break on plateaus.
  GeolocationPrediction tieBreakProblem(const Block& block) const {
    return blockProblem(joint_, block, othersInformation(block), tie_break_objective_);
  }

  /// The score of the block's `sequences` in its own problem (the arithmetic of its search).
  double scoreOf(const GeolocationPrediction& problem,
                 const std::vector<Sequence>& sequences) const {
    std::vector<std::vector<double>> steps;
    for (int t = 0; t < options_.decisions; ++t) {
      std::vector<double> rolls;
      for (std::size_t k = 0; k < sequences.size(); ++k) {
        rolls.push_back(problem.options(static_cast<int>(k))[sequences[k][t]]);
      }
      for (int s = 0; s < hold_; ++s) steps.push_back(rolls);
    }
    return problem.score(*problem.rollout(steps));
  }

  bool improves(double candidate, double current) const {
    return candidate > current + options_.relative_improvement * std::abs(current);
  }

  /// `decides_doubling`: the search's leaves count for the doubling rule (the team's objective).
  Plan<double> search(const GeolocationPrediction& problem, const Deadline& deadline,
                      bool decides_doubling) {
    TreeSearchOptions tree;
    tree.decisions = options_.decisions;
    tree.max_doublings = doubling_;
    tree.first_doubling = doubling_;
    tree.deadline_check_interval = 16;
    ExhaustiveTreeSearch<GeolocationPrediction> search(tree);
    const Clock::time_point start = Clock::now();
    Plan<double> best = search.solve(problem, deadline);
    if (problem.robotCount() == 1 && best.status != PlannerStatus::kTimeout) {
      const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
      fastest_single_search_ =
          fastest_single_search_ > 0.0 ? std::min(fastest_single_search_, seconds) : seconds;
    }
    search_seconds_ += std::chrono::duration<double>(Clock::now() - start).count();
    if (decides_doubling) any_leaf_gained_ = any_leaf_gained_ || search.anyLeafGained();
    nodes_expanded_ += best.nodes_expanded;
    return best;
  }

  /// A plan of the full horizon (the EETS's incumbent, so viable).
  bool complete(const Plan<double>& plan) const {
    return plan.status != PlannerStatus::kInfeasible &&
           static_cast<int>(plan.options.size()) == options_.decisions;
  }

  /// Per robot of the searched block, its option sequence in `plan`.
  static std::vector<Sequence> sequencesOf(const Plan<double>& plan) {
    std::vector<Sequence> sequences(plan.options.front().size());
    for (const std::vector<int>& joint : plan.options) {
      for (std::size_t k = 0; k < joint.size(); ++k) sequences[k].push_back(joint[k]);
    }
    return sequences;
  }

  double jointValue() const { return joint_.value(*joint_.rollout(plan().controls)); }

  const GeolocationPrediction& joint_;
  const CoordinateDescentOptions& options_;
  int doubling_;
  int hold_;
  int robots_;
  std::vector<GeolocationPrediction> alone_;  ///< Per robot, alone with zero prior information.
  std::vector<std::optional<Sequence>> sequences_;
  std::vector<Information> contributions_;  ///< Per robot: what its sequence adds per target.
  bool tie_break_;
  Objective tie_break_objective_;
  std::vector<double> objective_by_round_;
  int rounds_ = 0;
  int seeded_robots_ = 0;
  bool any_leaf_gained_ = false;
  std::int64_t nodes_expanded_ = 0;
  double fastest_single_search_ = 0.0;  ///< Of one robot, completed [s] (0 until one ran).
  double finishing_seconds_ = 0.0;
  double search_seconds_ = 0.0;
};

}  // namespace

std::string CoordinateDescentOptions::validate() const {
  if (decisions < 1) return "decisions: must be >= 1, got " + std::to_string(decisions);
  if (max_doublings < 0 || max_doublings > 8) {
    return "max_doublings: must be in [0, 8], got " + std::to_string(max_doublings);
  }
  if (max_rounds < 0) return "max_rounds: must be >= 0, got " + std::to_string(max_rounds);
  if (max_block_robots < 1 || max_block_robots > 4) {
    return "max_block_robots: must be in [1, 4], got " + std::to_string(max_block_robots);
  }
  if (!(relative_improvement >= 0.0 && relative_improvement < 1.0)) {
    return "relative_improvement: must be in [0, 1)";
  }
  return {};
}

std::string coordinateDescentStatusName(CoordinateDescentStatus status) {
  switch (status) {
    case CoordinateDescentStatus::kConverged:
      return "converged";
    case CoordinateDescentStatus::kDeadline:
      return "deadline";
    case CoordinateDescentStatus::kRoundLimit:
      return "round_limit";
    case CoordinateDescentStatus::kInfeasible:
      return "infeasible";
  }
  return "unknown";
}

CoordinateDescentPlanner::CoordinateDescentPlanner(const CoordinateDescentOptions& options)
    : options_(options) {
  if (const std::string error = options_.validate(); !error.empty()) {
    throw InvalidArgument("CoordinateDescentOptions." + error);
  }
}

CoordinateDescentResult CoordinateDescentPlanner::solve(const GeolocationPrediction& problem,
                                                        const Deadline& deadline,
                                                        const Plan<double>* previous) const {
  CoordinateDescentResult result;
  result.objective = -std::numeric_limits<double>::infinity();
  result.plan.status = PlannerStatus::kInfeasible;
  std::int64_t nodes = 0;
  const double budget = deadline.secondsLeft();  // infinite without a deadline
  double seed_seconds = 0.0;                     ///< What the last hold's seed cost.
  for (int doubling = 0; doubling <= options_.max_doublings; ++doubling) {
    const int hold = 1 << doubling;
    if (doubling < options_.max_doublings && !problem.canObserveWithin(options_.decisions * hold)) {
      continue;  // nothing can be gained at this hold: it would be doubled anyway
    }
    if (!result.plan.empty() && deadline.secondsLeft() < 2.0 * seed_seconds) {
      // A plan exists; seeding a longer hold (its searches are unbounded) would end late.
      result.status = CoordinateDescentStatus::kDeadline;
      result.plan.status = PlannerStatus::kTimeout;
      break;
    }
    Descent descent(problem, options_, doubling);
    const bool seeded = descent.seed(previous);
    seed_seconds = descent.searchSeconds();
    if (!seeded) {
      nodes += descent.nodesExpanded();
      continue;  // infeasible at this hold; a longer hold may not be
    }
    result.status = descent.improve(deadline, std::isfinite(budget) ? budget : 0.0);
    result.plan = descent.plan();
    nodes += descent.nodesExpanded();
    result.plan.status = result.status == CoordinateDescentStatus::kDeadline
                             ? PlannerStatus::kTimeout
                             : PlannerStatus::kApproximateSolution;
    result.objective = problem.value(*problem.rollout(result.plan.controls));
    result.rounds = descent.rounds();
    result.seeded_robots = descent.seededRobots();
    result.objective_by_round = descent.objectiveByRound();
    if (result.status == CoordinateDescentStatus::kDeadline) break;
    if (result.plan.gains_information || descent.anyLeafGained()) break;
  }
  if (result.plan.empty()) {
    result = CoordinateDescentResult();
    result.objective = -std::numeric_limits<double>::infinity();
    result.status = CoordinateDescentStatus::kInfeasible;
  }
  result.plan.nodes_expanded = nodes;
  return result;
}

}  // namespace igmpc
