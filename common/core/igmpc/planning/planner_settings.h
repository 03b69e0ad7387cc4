// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>

namespace igmpc {

/// Control strategies of Section 4: MPC with EETS, the greedy one-step method, a fixed control
/// and a random admissible option per step.
enum class Strategy { kMpc, kGreedy, kFixed, kRandom };

/// "mpc", "greedy", "fixed" or "random" (what parseStrategy reads).
std::string strategyName(Strategy strategy);
/// Parses "mpc", "greedy", "fixed" or "random"; throws InvalidArgument otherwise.
Strategy parseStrategy(const std::string& text);

/// How the mpc and greedy strategies search a team's joint options (geolocation; SPLAM has one
/// robot).
enum class TeamSearch {
  kExact,              ///< EETS over the joint tree, Nw^(N n) sequences (branch and bound).
  kCoordinateDescent,  ///< Anytime: each robot's own EETS in turn, the others held fixed
                       ///< (CoordinateDescentPlanner), until converged or the deadline.
  /// kExact while one step's joint options (the product of the robots' option counts) are at
  /// most kExactJointOptions, kCoordinateDescent beyond: the joint tree's every node has that
  /// many children (16 UAVs with 3 options: 43 million, 11 GiB and 18-83 s a greedy step).
  kAuto,
};

/// The largest joint option count per step that TeamSearch::kAuto searches exactly (3^10: ten
/// UAVs with three options each).
inline constexpr double kExactJointOptions = 59049;

/// "exact", "coordinate_descent" or "auto" (what parseTeamSearch reads).
std::string teamSearchName(TeamSearch team_search);
/// Parses "exact", "coordinate_descent" or "auto"; throws InvalidArgument otherwise.
TeamSearch parseTeamSearch(const std::string& text);

/// The heuristic long-term reward of the exact geolocation MPC (Section 5.4;
/// GeolocationPrediction::setLongTermReward; docs/models.md "A long-term reward"): plans equal
/// on the objective and the plateau tie-break are ranked by how soon, discounted, the team's
/// end poses could see each target, the weakest targets first. Off by default.
struct LongTermRewardSettings {
  bool enabled = false;   ///< Rank ties by the reward (mpc with the exact team search only).
  double discount = 0.9;  ///< gamma per step to a view, in (0, 1).
};

/// Planner settings shared by both missions.
struct PlannerSettings {
  Strategy strategy = Strategy::kMpc;  ///< How each step is planned.
  int horizon = 5;                     ///< N (decisions) for mpc; greedy always uses 1.
  int max_doublings = 3;               ///< Horizon doublings allowed when nothing is gained.
  bool refine = false;                 ///< Continuous refinement of the EETS plan (mpc only).
  double deadline_seconds = 1e30;      ///< Planning budget per step; the best-so-far is used after.
  TeamSearch team_search = TeamSearch::kAuto;  ///< mpc and greedy.
  /// Threads of the exact search (TreeSearchOptions::threads), in [1, 256]; the plan is the same
  /// for any count.
  int threads = 1;
  /// Exact search (mpc, kExact) with a min- or max-eig objective: plans of equal score are ranked
  /// by the plateau tie-break (GeolocationPrediction::setPlateauTieBreak, docs/models.md
  /// "Breaking ties on plateaus"). The plan stays optimal for the objective. False: the objective
  /// alone, which on a plateau doubles the horizon to the maximum and flies straight.
  bool tie_break = true;
  /// The heuristic long-term reward (geolocation, exact mpc); off by default.
  LongTermRewardSettings long_term_reward;

  /// Empty if valid, else the first bad field and why.
  std::string validate() const;
};

}  // namespace igmpc
