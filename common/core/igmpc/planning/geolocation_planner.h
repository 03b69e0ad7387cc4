// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>
#include <random>
#include <span>
#include <vector>

#include "igmpc/constraints/no_go_zone.h"
#include "igmpc/estimation/geolocation_belief.h"
#include "igmpc/objectives/objective.h"
#include "igmpc/planning/coordinate_descent_planner.h"
#include "igmpc/planning/geolocation_prediction.h"
#include "igmpc/planning/plan.h"
#include "igmpc/planning/plan_refiner.h"
#include "igmpc/planning/strategy.h"

namespace igmpc {

/// Everything the centralised geolocation planner needs that does not change during a mission.
struct GeolocationPlannerConfig {
  std::vector<PlanningUav> uavs;    ///< The team, in scenario order.
  std::vector<double> fixed_rolls;  ///< Per UAV: the constant roll of the fixed strategy [rad].
  WorkingArea area;                 ///< The box the UAVs must stay inside (eq. 2).
  double safety_distance = 20.0;    ///< Added to each target's 95% ellipse major axis [m].
  /// The planner keeps clear of each zone widened by this many standard deviations of the shift
  /// the next update can give its estimate (nextUpdateShiftStddev); 0: the zones alone.
  double zone_shift_sigmas = 3.0;
  double step_seconds = 1.0;  ///< The length of a step [s].
  int arc_samples = 4;        ///< Sub-points of each step's arc checked against the zones.
  PlannerSettings settings;   ///< Strategy, horizon N, deadline and search settings.
};

/// Result of planning one step.
struct GeolocationPlanningResult {
  Plan<double> plan;                 ///< The plan to fly (refined if the refinement was accepted).
  bool refinement_tried = false;     ///< A refiner was asked (mpc with refine and a search plan).
  bool refinement_accepted = false;  ///< Its plan replaced the seed (true score not lower).
  double seed_score = 0.0;           ///< The score of the plan before refinement.
  std::string refinement_status;     ///< The refiner's solver status, when one was tried.
  /// How the refinement ended, when one was tried.
  std::optional<RefinementStatus> refinement;
  /// Set when the team was planned by coordinate descent (settings.team_search): how it ended
  /// and how many improvement rounds it ran.
  std::optional<CoordinateDescentStatus> team_search_status;
  int team_search_rounds = 0;  ///< The coordinate-descent rounds (0 for the exact search).
};

/// Builds the N-step problem from the current belief (dynamic no-go zones from the 95% ellipses,
/// Section 4.2.2) and solves it with the configured strategy, then refines it if asked.
class GeolocationPlanner {
 public:
  /// The planner of `config`; `refiner` (may be null; must outlive the planner) refines mpc plans
  /// when settings.refine is set. Throws InvalidArgument unless there is one fixed roll per UAV
  /// and the settings are valid (PlannerSettings::validate).
  GeolocationPlanner(GeolocationPlannerConfig config, GeolocationRefiner* refiner = nullptr);

  /// The configuration it plans with.
  const GeolocationPlannerConfig& config() const { return config_; }

  /// The safe region for the current belief: the area and the paper's zones (Section 4.2.2).
  /// Constraints are judged and recorded against it.
  SafeRegion safeRegion(const GeolocationBelief& belief) const;
  /// The region plans keep inside of: safeRegion with each zone widened for the shift the next
  /// update can give its estimate (zone_shift_sigmas, widenedForNextUpdate).
  SafeRegion planningRegion(const std::vector<UavPose>& poses,
                            const GeolocationBelief& belief) const;

  /// True if applying `controls` (one roll per UAV) for one step from `poses` satisfies every
  /// hard constraint in force for `belief`: the check of an executed step.
  bool feasibleStep(const std::vector<UavPose>& poses, const GeolocationBelief& belief,
                    const std::vector<double>& controls) const;

  /// The joint control to apply now: the plan's first, or, with no plan, each UAV's option
  /// closest to its current roll (plan() always returns a plan; a plan from elsewhere, such as
  /// the bench's baseline planners, may be empty).
  std::vector<double> firstControls(const GeolocationPlanningResult& result,
                                    const std::vector<UavPose>& poses) const;

  /// The plan when the strategy found none of the full horizon (recursive feasibility, docs/
  /// models.md "Plans that can always go on"). Per UAV: what remains of its part of
  /// `previous_plan` (may be null) if that is still clear and ends where a loiter is; else the
  /// shortest safe manoeuvre from its pose (turn, level, loiter; back into the area first if it
  /// is outside) against the planning region, then against the paper's zones; else the last
  /// resort (lastResort), whose escape searches stop at `deadline`. Never empty; its length is
  /// the horizon, the committed remainder's or the escape's.
  Plan<double> safeFallback(const std::vector<UavPose>& poses, const GeolocationBelief& belief,
                            const Plan<double>* previous_plan = nullptr,
                            const Deadline& deadline = Deadline::never()) const;

  /// The team search plan() uses: settings.team_search, with kAuto resolved for this team.
  TeamSearch teamSearch() const;

  /// `previous_plan` (may be null) is the plan of the previous step: coordinate descent
  /// (settings.team_search) seeds from it shifted by one step, and MPC flies it on (shifted by
  /// one step) when it scores as well as the new optimum, so that an observation predicted at
  /// the end of the horizon is not postponed step after step (see keepCommittedPlanOnTies).
  GeolocationPlanningResult plan(const std::vector<UavPose>& poses, const GeolocationBelief& belief,
                                 const Objective& objective, std::mt19937_64& random,
                                 const Deadline& deadline,
                                 const Plan<double>* previous_plan = nullptr) const;

 private:
  /// One UAV's rolls (`steps` of them, or one) when no safe manoeuvre exists (a zone moved onto
  /// it or next to it), from its problems `alone` against the planning region and then the
  /// paper's zones. Candidates: its options, then a sweep of the rolls the bank and roll-rate
  /// limits admit this step (level first, steepest last). In order: the first candidate that is
  /// feasible and viable in the first region that has one; the escape of the UAV
  /// (GeolocationPrediction::escapeManoeuvre), in the planning region, then the paper's; the first
  /// feasible candidate from where an escape leads (escapeAfter), then the first feasible; if no
  /// candidate is feasible, the candidates ranked by how deep they go into a zone and how far out
  /// of the area beyond where they start: the first from where an escape leads, else the least
  /// violating. The escape searches share one EscapeBudget that ends at `deadline`.
  std::vector<double> lastResort(std::span<const GeolocationPrediction> alone, int steps,
                                 const Deadline& deadline) const;

  GeolocationPlannerConfig config_;
  GeolocationRefiner* refiner_;
};

}  // namespace igmpc
