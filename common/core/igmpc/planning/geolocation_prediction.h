// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "igmpc/constraints/no_go_zone.h"
#include "igmpc/estimation/geolocation_belief.h"
#include "igmpc/models/uav_model.h"
#include "igmpc/objectives/objective.h"
#include "igmpc/planning/plan.h"
#include "igmpc/sensors/bearing_elevation_camera.h"

namespace igmpc {

/// One UAV as the planner sees it: its model, camera and roll options (Nw values).
struct PlanningUav {
  UavModel model;                    ///< Its kinematics and roll limits.
  BearingElevationCamera camera;     ///< Its camera.
  std::vector<double> roll_options;  ///< [rad]
};

/// The N-step prediction of the geolocation mission (eq. 26) under Assumptions I and II: target
/// estimates are held at time k, visibility is predicted from them, information accumulates
/// H^T R^-1 H, and the safe region is fixed over the horizon. A tree-search problem for
/// ExhaustiveTreeSearch (see there for the interface), with search tables: the UAVs fly
/// independently of each other, so each UAV's own option tree (Nw^N leaves, not Nw^(N n)) is
/// flown once per search and the joint tree only adds the precomputed information increments.
class GeolocationPrediction {
 public:
  using Control = double;  ///< Roll command [rad].

  /// A node of the search tree: the team's state after the decisions on its path.
  struct Node {
    std::vector<UavPose> poses;                ///< Per UAV, in scenario order.
    std::vector<Eigen::Matrix3d> information;  ///< Per target, in belief order.
    int observations = 0;  ///< Observations predicted along the path from the root.
    /// Caches that expand() keeps up to date; callers never need to set them. Per UAV, the
    /// (cos, sin) of its heading (one sincos per step); empty means "compute".
    std::vector<Eigen::Vector2d> heading_directions;
    /// Per target, the ascending eigenvalues of its block, kept by the search tables for the
    /// eigenvalue objectives; empty means "not cached".
    std::vector<Eigen::Vector3d> eigenvalues;
  };

  /// Per-search precomputation (see HasSearchTables in exhaustive_tree_search.h): every UAV's own
  /// option tree, flown once, with the information each decision adds, and for every node of it
  /// the most any continuation can add to each target (for the branch-and-bound upper bound).
  class SearchTables {
   public:
    SearchTables() = default;
    /// False if the tables were not built (too large, or the deadline passed).
    bool valid() const { return problem_ != nullptr; }
    /// The child whose UAVs' own option sequences are `sequences`; equals expand() bit for bit.
    bool expand(const Node& parent, int depth, std::span<const int> sequences, Node* child) const;
    /// At least the score of every full-depth leaf below `node` (-infinity if there is none). For
    /// min eig, per target j with node block A and the most any continuation adds, L (sum of the
    /// largest eigenvalues of the increments) and T (sum of their traces):
    ///   lambda_min(A + D) <= min(lambda_1(A) + L, (lambda_1 + lambda_2 + T) / 2, (tr A + T) / 3)
    /// (Weyl's inequality, and the Ky Fan bound on the mean of the k smallest eigenvalues). The
    /// analogous bounds are used for max eig, trace and log det of the information.
    double upperBound(const Node& node, int depth, std::span<const int> sequences) const;
    /// At least the tie-break score (setPlateauTieBreak) of every full-depth leaf below `node`:
    /// the sum of the logs of upperBound of each plateau target's block alone; 0 without one.
    double tieBreakUpperBound(const Node& node, int depth, std::span<const int> sequences) const;
    /// At least the long-term reward (setLongTermReward) of every full-depth leaf below `node`
    /// (-infinity if there is none): sum_j g_j max_i of the largest view term
    /// gamma^(d_ij / L_i) of UAV i's own full-depth leaves below its node, which the tables
    /// hold. Each UAV's term depends on its own end pose alone, so this is at least the reward
    /// of every joint leaf, and equals it at full depth. 0 without a reward; +infinity (no
    /// pruning) if the tables were built before the reward was set.
    double longTermRewardUpperBound(const Node& node, int depth,
                                    std::span<const int> sequences) const;

   private:
    friend class GeolocationPrediction;

    /// upperBound for `objective` of the information blocks of targets `blocks`.
    double boundOf(const Objective& objective, std::span<const int> blocks, const Node& node,
                   int depth, std::span<const int> sequences) const;

    /// The information one UAV adds about one target at one step of a decision.
    struct Increment {
      int step = 0;
      int target = 0;
      Eigen::Matrix3d information;
    };
    /// One UAV's decision from its node at depth d to a node at depth d + 1.
    struct Edge {
      bool feasible = false;
      UavPose pose;
      Eigen::Vector2d heading_direction = Eigen::Vector2d::Zero();
      int first_increment = 0;
      int increment_count = 0;
    };
    /// A UAV's own option tree; node (d, s) is stored at level_offsets[d] + s.
    struct RobotTree {
      int option_count = 0;
      std::vector<int> level_offsets;
      std::vector<Edge> edges;  ///< By the node the decision leads to (entry 0, the root, unused).
      std::vector<Increment> increments;
      std::vector<char> alive;  ///< Some continuation of the node reaches full depth feasibly.
      /// Per node and target: (sum of largest eigenvalues, sum of traces) of the increments of
      /// the best continuation for each, 2 * targets numbers per node.
      std::vector<double> gains;
      /// With a long-term reward, per node and target: the largest view term of any full-depth
      /// leaf below it (longTermViewTerm), targets numbers per node; else empty.
      std::vector<double> reward_terms;
    };

    const GeolocationPrediction* problem_ = nullptr;
    int decisions_ = 0;
    int hold_steps_ = 0;
    std::vector<RobotTree> robots_;
  };

  /// `arc_samples` is how many sub-points of each step's arc are checked against the zones.
  GeolocationPrediction(std::vector<PlanningUav> uavs, std::vector<UavPose> poses,
                        const GeolocationBelief& belief, SafeRegion safe_region,
                        Objective objective, double step_seconds, int arc_samples = 4);

  /// The number of UAVs n.
  int robotCount() const { return static_cast<int>(uavs_.size()); }
  /// The number of targets in the belief.
  int targetCount() const { return static_cast<int>(estimates_.size()); }
  /// UAV `robot`'s roll options [rad].
  std::span<const double> options(int robot) const { return uavs_[robot].roll_options; }
  /// The node of step k: the current poses and the belief's information.
  const Node& root() const { return root_; }
  /// The child of `parent` when every UAV holds its roll of `joint` [rad] for `hold_steps` steps,
  /// accumulating the predicted information H^T R^-1 H of each target in view (eq. 26); false if
  /// a hard constraint (bank, roll rate, area, no-go zone) is violated.
  bool expand(const Node& parent, std::span<const double> joint, int hold_steps, Node* child) const;
  /// True if every UAV can loiter clear of everything from `node` (loiterClear): the terminal
  /// condition of every plan, which makes the constraints recursively feasible.
  bool viable(const Node& node) const;
  /// The terminal set (recursive feasibility, docs/models.md "Plans that can always go on"): the
  /// roll of a loiter the UAV can fly for ever from `pose` (heading (cos, sin) `direction`): the
  /// circle of its current roll if that is not level, else roll towards the bank limit of one
  /// side at the roll-rate limit and hold it, with every roll-in step clear as any step; the
  /// circle inside the area and clear of every zone by the arcs' bulge (closed form). Left before
  /// right; nullopt if no circle is clear. What remains of such a
  /// manoeuvre after a step is one again, so a plan that ends here leaves the next step a safe
  /// continuation, whatever the options are, while the zones do not move (Assumption I).
  std::optional<double> loiterRoll(int uav, const UavPose& pose,
                                   const Eigen::Vector2d& direction) const;
  /// The rolls of the first `steps` steps of the shortest safe manoeuvre from UAV `uav`'s root
  /// pose: turn towards one side at the roll-rate limit for k steps, roll towards level for m
  /// steps, then loiter (loiterRoll), k + m smallest, left before right at equal length. A UAV
  /// outside the working area may fly outside it until it is back in (the shortest return);
  /// the zones are kept clear throughout. nullopt if no such manoeuvre of at most a full turn
  /// and a crossing of the area exists.
  std::optional<std::vector<double>> safeManoeuvre(int uav, int steps) const;
  /// What escape searches may spend: steps to fly (under 1 us each) and a time to stop at. One
  /// budget can be shared by several searches.
  struct EscapeBudget {
    int steps = 20000;                      ///< Steps the searches may still fly.
    Deadline deadline = Deadline::never();  ///< When the searches stop.
  };
  /// The rolls of the first `steps` steps (more if the escape itself is longer) of the shortest
  /// escape of UAV `uav` from a zone that moved or appeared over it or next to it, where no
  /// safeManoeuvre exists: a depth-first search, deepened a step at a time up to kEscapeDepth
  /// steps, over the rolls towards level, half and full bank either side at the roll-rate limit,
  /// for a sequence that stays in the working area, enters no zone, ends each step inside a zone
  /// no nearer its centre than it began (it may turn there, where a plan must fly steadily out,
  /// which can lead out of the area), and ends where a loiter is clear (loiterRoll), which it
  /// then flies. nullopt if the UAV is outside the area, or no such sequence was found before
  /// `budget` (null: a budget of its own) ran out.
  std::optional<std::vector<double>> escapeManoeuvre(int uav, int steps,
                                                     EscapeBudget* budget = nullptr) const;
  /// escapeManoeuvre from where one step of `roll` leads, whatever that step enters (for a step
  /// no roll can keep clear: which roll leaves a way out); `roll` first.
  std::optional<std::vector<double>> escapeAfter(int uav, double roll, int steps,
                                                 EscapeBudget* budget = nullptr) const;
  /// Deepest escapeManoeuvre searched [steps].
  static constexpr int kEscapeDepth = 8;
  /// Radius of UAV `uav`'s loiter circle at its bank limit [m].
  double loiterRadius(int uav) const;
  /// The objective's score of value(node): higher is better.
  double score(const Node& node) const { return objective_.score(value(node)); }

  /// Ranks plans of equal score lexicographically by the plateau tie-break (HasTieBreak in
  /// exhaustive_tree_search.h; docs/models.md "Breaking ties on plateaus"):
  ///   sum over the plateau's targets j of log m(Y_j),
  /// m the objective's measure of one block (lambda_min for min eig, lambda_max for max eig),
  /// the plateau's targets those whose m at the root is the objective's value (to a relative
  /// 1e-9). With fewer than two targets on the plateau there is none: no tie-break is set
  /// (hasTieBreak() false). Only for min or max eig of information (hasPlateaus), else
  /// InvalidArgument; false: ranks by score alone.
  void setPlateauTieBreak(bool enabled);
  /// True if a plateau tie-break is set (setPlateauTieBreak).
  bool hasTieBreak() const { return tie_break_; }
  /// The plateau's targets (empty without a tie-break), ascending.
  const std::vector<int>& tieBreakTargets() const { return tie_break_targets_; }
  /// The tie-break score of `node`; 0 without a tie-break.
  double tieBreakScore(const Node& node) const;

  /// Adds the heuristic long-term reward (Section 5.4; HasLongTermReward in
  /// exhaustive_tree_search.h; docs/models.md "A long-term reward") with discount `discount`
  /// per step, in (0, 1), else InvalidArgument; nullopt removes it. The reward of a node is
  ///   R = sum_j g_j max_i gamma^(d_ij / L_i),
  /// d_ij = | rho_ij - h_ij tan(phi_i) | the horizontal distance [m] from UAV i's pose to the
  /// ring round target j's held estimate from which the UAV, banked at its widest roll option
  /// phi_i with the target abeam, has it on its optical axis (rho_ij the horizontal distance
  /// to the estimate, h_ij the height above it; the term is 0 for a target level with or above
  /// the UAV, 1 if the view reaches the horizon), L_i its step length [m], so d_ij / L_i is the
  /// steps of flight to the ring; g_j = min_k m_k / m_j (1 for the weakest targets), m_j the
  /// smallest eigenvalue of target j's information at the root. Plans equal on the objective
  /// and the tie-break are ranked by it.
  void setLongTermReward(std::optional<double> discount);
  /// True if a long-term reward is set (setLongTermReward).
  bool hasLongTermReward() const { return reward_discount_.has_value(); }
  /// The reward's discount per step gamma; nullopt without a reward.
  std::optional<double> longTermRewardDiscount() const { return reward_discount_; }
  /// The reward's per-target priorities g_j (empty without a reward), in belief order.
  const std::vector<double>& longTermRewardPriorities() const { return reward_priorities_; }
  /// The long-term reward R of `node` (setLongTermReward), in [0, sum_j g_j]; 0 without one.
  double longTermReward(const Node& node) const;
  /// UAV `uav`'s view term gamma^(d / L) for target `target` from `pose` (setLongTermReward);
  /// 0 without a reward.
  double longTermViewTerm(int uav, const UavPose& pose, int target) const;
  /// The objective's measure of the node's information, blockdiag(I_j) (eq. 26).
  double value(const Node& node) const;
  /// The observations predicted along the path to `node`.
  int observations(const Node& node) const { return node.observations; }

  /// False only if no sequence of `steps` steps can see any target: each is farther from every
  /// UAV than the UAV can fly plus the ground footprint of its camera at its widest roll option.
  /// No plan can then change the objective (the search skips such a horizon when it may double).
  bool canObserveWithin(int steps) const;

  /// Tables for a search of `decisions` decisions of `hold_steps` steps; invalid if the UAVs' own
  /// trees would be too large to hold (the search then expands nodes one by one) or if
  /// `deadline` passes while they are built (up to 4e6 entries; the clock is read every 64
  /// decisions flown).
  SearchTables searchTables(int decisions, int hold_steps,
                            const Deadline& deadline = Deadline::never()) const;

  /// Rolls out a whole control sequence `controls[t][i]` from the root; nullopt if any hard
  /// constraint (bank, roll rate, area, no-go zone) is violated. The true objective of a plan.
  std::optional<Node> rollout(const std::vector<std::vector<double>>& controls) const;

  /// The UAVs, in scenario order.
  const std::vector<PlanningUav>& uavs() const { return uavs_; }
  /// The target estimates held over the horizon (Assumption I), world ENU [m], in belief order.
  const std::vector<Eigen::Vector3d>& estimates() const { return estimates_; }
  /// The belief the prediction starts from: per target (ids 0, 1, ... in order) its held
  /// estimate and the root's information, for building a variant of this problem.
  GeolocationBelief rootBelief() const;
  /// The safe region, fixed over the horizon (Assumption I).
  const SafeRegion& safeRegion() const { return safe_region_; }
  /// The objective plans are scored by.
  const Objective& objective() const { return objective_; }
  /// The length of a step [s].
  double stepSeconds() const { return step_seconds_; }
  /// Sub-points of each step's arc checked against the zones.
  int arcSamples() const { return arc_samples_; }

  /// Most sub-points per step `arc_samples` may ask for: each option's arc is precomputed into a
  /// fixed array of this size (no allocation while the tree is searched). At 64, a 30 m step at the
  /// paper's 30 deg bank is checked as chords of 0.47 m that stray 0.2 mm from the arc.
  static constexpr int kMaxArcSamples = 64;

 private:
  /// One step at a constant roll, in the body frame of the step's start pose: a step from any
  /// pose is this arc rotated by the heading (no trigonometry per sub-sample).
  struct Arc {
    double roll = 0.0;
    double cos_roll = 1.0;
    double sin_roll = 0.0;
    double swept = 0.0;  ///< Heading change over the step [rad].
    double cos_swept = 1.0;
    double sin_swept = 0.0;
    /// (forward, left) of sub-samples 1..arc_samples [m].
    std::array<Eigen::Vector2d, kMaxArcSamples> points;
    /// How far the arc bulges out of the chord between two sub-samples (the sagitta) [m]: the
    /// chords are checked against zones widened, and an area narrowed, by it, so the flown arc
    /// itself keeps clear.
    double bulge = 0.0;
  };

  /// How a step may move in a zone whose disc already contains its start (the zone moved or
  /// appeared over the UAV).
  enum class InsideZoneRule {
    kSteadilyOut,    ///< Every sub-point farther from the centre than the one before (plans).
    kNoDeeperAtEnd,  ///< The step ends no nearer the centre than it starts (escapeManoeuvre).
  };

  Arc makeArc(const UavModel& model, double roll) const;
  /// escapeManoeuvre from `pose` (heading (cos, sin) `direction`), `rolls` flown before it.
  std::optional<std::vector<double>> escapeFrom(int uav, const UavPose& pose,
                                                const Eigen::Vector2d& direction,
                                                std::vector<double> rolls, int steps,
                                                EscapeBudget* budget) const;
  /// The UAV's precomputed arc for `roll` if it is one of its options, else `scratch` filled.
  const Arc& arcFor(int uav, double roll, Arc* scratch) const;
  /// Moves `pose` one step along `arc`; false if the roll is inadmissible or the arc leaves the
  /// safe region. `direction` is (cos, sin) of the heading, updated with it. With `returning`
  /// the working area is not enforced (a UAV outside it, flying back); the zones are.
  bool flyStep(int uav, const Arc& arc, UavPose* pose, Eigen::Vector2d* direction,
               bool returning = false, InsideZoneRule inside = InsideZoneRule::kSteadilyOut) const;
  /// SafeRegion::containsPath with zones out of reach of the step skipped, for the chords of an
  /// arc that bulges `bulge` beyond them; the area only unless `returning`. In a zone whose disc
  /// contains the start, `inside` says how the step may move (within the bulge of its edge, it
  /// must fly steadily out).
  bool pathClear(int uav, std::span<const Eigen::Vector2d> points, double bulge,
                 bool returning = false,
                 InsideZoneRule inside = InsideZoneRule::kSteadilyOut) const;
  /// Radius [m] of the circle UAV `uav` flies holding roll `roll` (|roll| > 0).
  double circleRadius(int uav, double roll) const;
  /// True if the circle the UAV flies from `pose` holding roll `roll` (|roll| > 0) is inside the
  /// area and clear of every zone by `bulge` (the sagitta its arcs are checked with) and 1e-6 of
  /// its radius [m].
  bool circleClear(int uav, const UavPose& pose, const Eigen::Vector2d& direction, double roll,
                   double bulge) const;
  /// Calls visit(target, H^T R^-1 H) for every target the UAV sees from `pose`.
  template <typename Visit>
  void observe(int uav, const UavPose& pose, const Eigen::Vector2d& direction, const Arc& arc,
               Visit&& visit) const;
  bool cachesEigenvalues() const;
  /// The objective's measure of target `target`'s block alone.
  double blockValue(const Node& node, int target) const;

  std::vector<PlanningUav> uavs_;
  std::vector<Eigen::Vector3d> estimates_;
  SafeRegion safe_region_;
  Objective objective_;
  bool tie_break_ = false;
  std::vector<int> tie_break_targets_;     ///< The plateau's targets (setPlateauTieBreak).
  std::optional<double> reward_discount_;  ///< gamma of the long-term reward, if set.
  std::vector<double> reward_priorities_;  ///< g_j of the long-term reward, per target.
  /// Per UAV and target (targetCount() per UAV): the radius [m] of the reward's ring round the
  /// estimate, h tan(widest roll) (infinity: seen from anywhere; -1: from nowhere).
  std::vector<double> view_radii_;
  std::vector<int> all_targets_;  ///< 0, 1, ..., targetCount() - 1.
  double step_seconds_;
  int arc_samples_;
  Node root_;
  std::vector<std::vector<Arc>> arcs_;  ///< Per UAV and roll option.
  /// Per UAV, option and side (left, right): the roll-in arcs of loiterRoll from that option's
  /// roll, and the bulge of the bank-limit arc (the circle's margin).
  std::vector<std::vector<std::array<std::vector<Arc>, 2>>> roll_ins_;
  std::vector<double> loiter_bulge_;
  std::vector<double> reach_;  ///< Per UAV: farthest a sub-point gets in a step [m].
};

}  // namespace igmpc
