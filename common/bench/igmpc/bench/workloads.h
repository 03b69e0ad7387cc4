// SPDX-License-Identifier: Apache-2.0
#pragma once

// Closed-loop planning workloads for the benchmarks: a mission stepped in one process, so every
// step poses the planner the problem a real run would (the belief, zones and poses of that step).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "igmpc/estimation/ekf_slam.h"
#include "igmpc/mission/geolocation_fusion_centre.h"
#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/mission/splam_mission.h"
#include "igmpc/mission/splam_robot_step.h"
#include "igmpc/planning/geolocation_prediction.h"
#include "igmpc/planning/plan.h"
#include "igmpc/planning/splam_prediction.h"
#include "igmpc/simulation/geolocation_simulator.h"
#include "igmpc/simulation/splam_simulator.h"

namespace igmpc::bench {

/// The shipped scenario `name` (for example "geolocation_paper") from the source tree.
std::string scenarioPath(const std::string& directory, const std::string& name);

/// The paper's geolocation mission (n = 2, m = 3) from scenarios/geolocation_paper.textproto.
GeolocationMissionConfig paperGeolocation(const std::string& scenario_directory);
/// The paper's mission grown to three UAVs and ten targets (n = 3, m = 10), same airframes.
GeolocationMissionConfig largerGeolocation(const std::string& scenario_directory);
/// The paper's mission with `robots` UAVs (1 to 8) and `targets` targets (1 to 40), all known at
/// the start: the paper's UAVs and targets first, then those of largerGeolocation, then more
/// spread over the working area, each UAV at its own altitude. (3, 10) is largerGeolocation.
GeolocationMissionConfig geolocationTeam(const std::string& scenario_directory, int robots,
                                         int targets);
/// The paper's SPLAM mission (20 features) from scenarios/splam_paper.textproto.
SplamMissionConfig paperSplam(const std::string& scenario_directory);

/// A geolocation mission stepped by whatever plan the caller chooses.
class GeolocationWorkload {
 public:
  explicit GeolocationWorkload(const GeolocationMissionConfig& config);
  // The fusion centre holds a reference to config_: not copied, not moved.
  GeolocationWorkload(const GeolocationWorkload&) = delete;
  GeolocationWorkload& operator=(const GeolocationWorkload&) = delete;

  /// The planning problem of the current step (as GeolocationPlanner::plan builds it).
  GeolocationPrediction problem() const;
  /// Applies the plan's first control, observes and fuses (GeolocationFusionCentre::advance,
  /// as igmpc run does).
  void advance(const Plan<double>& plan);
  int step() const { return centre_.step(); }
  /// The true poses and the fused belief of the current step (what GeolocationPlanner::plan
  /// takes).
  const std::vector<UavPose>& poses() const { return simulator_.poses(); }
  const GeolocationBelief& belief() const { return centre_.belief(); }

 private:
  GeolocationMissionConfig config_;
  GeolocationFusionCentre centre_;
  GeolocationSimulator simulator_;
};

/// A SPLAM mission stepped by whatever plan the caller chooses: the mission's world
/// (splamWorld) and its robot (SplamRobotStep), as `igmpc run` flies them.
class SplamWorkload {
 public:
  explicit SplamWorkload(const SplamMissionConfig& config);

  SplamPrediction problem() const { return robot_->problem(); }
  void advance(const Plan<UnicycleControl>& plan);
  int step() const { return robot_->step(); }
  int mappedFeatures() const { return static_cast<int>(robot_->belief().features.size()); }
  /// Steps the mission with EETS of `horizon` decisions until `features` are mapped or
  /// `max_steps` have passed, so the measured steps plan over a full map.
  void warmUp(int features, int horizon, int max_steps);

 private:
  // Behind pointers: a workload is returned by value, and the robot refers to its config.
  std::unique_ptr<SplamMissionConfig> config_;
  SplamSimulator world_;
  std::unique_ptr<SplamRobotStep> robot_;
};

/// The baseline the paper's complexity figure describes: every one of the (Nw)^(N n) sequences
/// rolled out from the root on its own (no prefix shared), with the same doubling, viability and
/// tie rules as ExhaustiveTreeSearch. `nodes_expanded` counts single-step expansions.
template <typename Problem>
Plan<typename Problem::Control> naiveRollouts(const Problem& problem, int decisions,
                                              int max_doublings) {
  using Control = typename Problem::Control;
  std::vector<std::vector<Control>> joints;
  std::vector<std::vector<int>> indices;
  std::vector<int> digits(problem.robotCount(), 0);
  while (true) {
    std::vector<Control> joint;
    for (int i = 0; i < problem.robotCount(); ++i) joint.push_back(problem.options(i)[digits[i]]);
    joints.push_back(joint);
    indices.push_back(digits);
    int i = problem.robotCount() - 1;
    while (i >= 0 && ++digits[i] == static_cast<int>(problem.options(i).size())) digits[i--] = 0;
    if (i < 0) break;
  }
  const double root_score = problem.score(problem.root());
  const int count = static_cast<int>(joints.size());
  Plan<Control> plan;
  std::int64_t expansions = 0;
  for (int doubling = 0, hold = 1; doubling <= max_doublings; ++doubling, hold *= 2) {
    std::optional<std::vector<int>> best;
    double best_score = 0.0;
    bool any_gain = false;
    std::vector<int> sequence(decisions, 0);
    std::vector<std::vector<Control>> controls;
    while (true) {
      controls.clear();
      for (int index : sequence) {
        for (int s = 0; s < hold; ++s) controls.push_back(joints[index]);
      }
      expansions += static_cast<std::int64_t>(controls.size());
      const auto node = problem.rollout(controls);
      if (node) {
        const double score = problem.score(*node);
        any_gain = any_gain || score > root_score;
        if ((!best || score > best_score) && problem.viable(*node)) {
          best = sequence;
          best_score = score;
        }
      }
      int d = decisions - 1;
      while (d >= 0 && ++sequence[d] == count) sequence[d--] = 0;
      if (d < 0) break;
    }
    plan = Plan<Control>();
    plan.hold_steps = hold;
    plan.doublings = doubling;
    if (best) {
      plan.status = PlannerStatus::kExactSolution;
      plan.score = best_score;
      plan.gains_information = best_score > root_score;
      for (int index : *best) {
        plan.options.push_back(indices[index]);
        for (int s = 0; s < hold; ++s) plan.controls.push_back(joints[index]);
      }
    }
    if (plan.gains_information || any_gain) break;
  }
  plan.nodes_expanded = expansions;
  return plan;
}

}  // namespace igmpc::bench
