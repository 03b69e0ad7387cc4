// SPDX-License-Identifier: Apache-2.0
// The checker is only worth its verdicts if it sees what it claims to: each test breaks one
// promise in a real record and expects the checker to say so, and a clean mission to pass.

#include <gtest/gtest.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "geolocation_run_checker.h"
#include "igmpc/core/angles.h"
#include "igmpc/scenario/run_record_io.h"
#include "igmpc/scenario/scenario.h"
#include "mission_spec.h"

namespace igmpc::check {
namespace {

GeolocationMissionConfig paperMission(int steps) {
  const Scenario scenario =
      loadScenario(std::string(IGMPC_SOURCE_DIR) + "/scenarios/geolocation_paper.textproto");
  GeolocationMissionConfig config = std::get<GeolocationMissionConfig>(scenario.mission);
  config.steps = steps;
  return config;
}

struct CheckedRun {
  GeolocationMissionConfig config;
  nlohmann::json run;
};

const CheckedRun& paperRun() {
  static const CheckedRun run = [] {
    CheckedRun result{paperMission(30), {}};
    result.run = nlohmann::json::parse(runRecordToJson(runGeolocationMission(result.config)));
    return result;
  }();
  return run;
}

TEST(GeolocationRunChecker, PaperMissionIsClean) {
  const Verdict verdict = checkGeolocationRun(paperRun().run, missionSpecOf(paperRun().config));
  EXPECT_TRUE(verdict.clean()) << verdict.summary();
  EXPECT_GT(verdict.observations, 10);
  // The replayed filter agrees with the library's to far below a metre.
  EXPECT_LT(verdict.largest_estimate_difference, 1e-7);
  // Measurement errors against the truth are chi-square with 2 degrees of freedom.
  const double mean = verdict.measurement_chi2 / verdict.observations;
  EXPECT_GT(mean, 1.0);
  EXPECT_LT(mean, 3.0);
}

TEST(GeolocationRunChecker, MovedPoseIsAKinematicError) {
  nlohmann::json run = paperRun().run;
  run["robots"][0]["poses"][5 * 10 + 0] =
      run["robots"][0]["poses"][5 * 10 + 0].get<double>() + 0.01;
  const Verdict verdict = checkGeolocationRun(run, missionSpecOf(paperRun().config));
  EXPECT_GE(verdict.kinematic_errors, 1);
  EXPECT_FALSE(verdict.clean());
}

TEST(GeolocationRunChecker, RollBeyondTheRateLimitIsALimitError) {
  GeolocationMissionConfig config = paperRun().config;
  for (GeolocationUavConfig& uav : config.uavs) uav.model.roll_rate_limit = 0.1;  // 5.7 deg
  const Verdict verdict = checkGeolocationRun(paperRun().run, missionSpecOf(config));
  EXPECT_GE(verdict.limit_errors, 1);
}

TEST(GeolocationRunChecker, SmallerAreaIsAnExit) {
  GeolocationMissionConfig config = paperRun().config;
  const nlohmann::json& poses = paperRun().run["robots"][0]["poses"];
  // Put the east edge between the first and the last pose of UAV 0.
  const double first = poses[0].get<double>();
  const double last = poses[5 * 30].get<double>();
  config.area.max_corner.x() = 0.5 * (first + last);
  config.area.min_corner.x() = std::min(first, last) - 1e4;
  ASSERT_NE(first, last);
  const Verdict verdict = checkGeolocationRun(paperRun().run, missionSpecOf(config));
  EXPECT_GE(verdict.area_exits + verdict.area_steps_outside, 1) << verdict.summary();
}

// A fixed-roll mission flown in an area too large to matter, to be judged against a smaller one.
nlohmann::json fixedRollRun(GeolocationMissionConfig& config, double roll) {
  config.planner.strategy = Strategy::kFixed;
  config.area.min_corner = {-1e6, -1e6};
  config.area.max_corner = {1e6, 1e6};
  for (GeolocationUavConfig& uav : config.uavs) uav.fixed_roll = roll;
  return nlohmann::json::parse(runRecordToJson(runGeolocationMission(config)));
}

// The box around every UAV's poses of steps 0..last.
WorkingArea boxAround(const nlohmann::json& run, int last) {
  WorkingArea area;
  area.min_corner = Eigen::Vector2d::Constant(1e300);
  area.max_corner = Eigen::Vector2d::Constant(-1e300);
  for (const nlohmann::json& robot : run["robots"]) {
    const int size = robot["pose_size"].get<int>();
    for (int k = 0; k <= last; ++k) {
      const Eigen::Vector2d point(robot["poses"][k * size].get<double>(),
                                  robot["poses"][k * size + 1].get<double>());
      area.min_corner = area.min_corner.cwiseMin(point);
      area.max_corner = area.max_corner.cwiseMax(point);
    }
  }
  return area;
}

TEST(GeolocationRunChecker, FlyingStraightOutOfTheAreaIsAnAvoidableExitAndNoReturn) {
  GeolocationMissionConfig config = paperMission(30);
  const nlohmann::json run = fixedRollRun(config, 0.0);
  config.area = boxAround(run, 10);
  const Verdict verdict = checkGeolocationRun(run, missionSpecOf(config));
  EXPECT_GE(verdict.area_exits, 1) << verdict.summary();
  EXPECT_EQ(verdict.avoidableAreaExits(), verdict.area_exits) << verdict.summary();
  EXPECT_GT(verdict.area_steps_outside, verdict.area_exits) << verdict.summary();
  EXPECT_EQ(verdict.area_steps_returning, 0) << verdict.summary();
  EXPECT_FALSE(verdict.clean());
}

TEST(GeolocationRunChecker, TurningAtTheBankLimitOutsideTheAreaIsAReturn) {
  GeolocationMissionConfig config = paperMission(30);
  const nlohmann::json run = fixedRollRun(config, config.uavs[0].model.bank_limit);
  // The east edge 30 m inside the easternmost circle: that UAV leaves and turns back.
  config.area = boxAround(run, 30);
  config.area.max_corner.x() -= 30.0;
  const Verdict verdict = checkGeolocationRun(run, missionSpecOf(config));
  EXPECT_GE(verdict.area_exits, 1) << verdict.summary();
  EXPECT_GE(verdict.area_steps_returning, 1) << verdict.summary();
  EXPECT_EQ(verdict.area_steps_outside, verdict.area_exits + verdict.area_steps_returning)
      << verdict.summary();
}

TEST(GeolocationRunChecker, CirclingOutsideTheAreaIsAReturnOnlyForAFullCircleAndADiameter) {
  GeolocationMissionConfig config = paperMission(60);
  const nlohmann::json run = fixedRollRun(config, config.uavs[0].model.bank_limit);
  // An area far from every circle: each UAV turns as hard as it may at every step, and never
  // comes back.
  config.area.min_corner = {1e5, 1e5};
  config.area.max_corner = {1e5 + 1.0, 1e5 + 1.0};
  const Verdict verdict = checkGeolocationRun(run, missionSpecOf(config));
  EXPECT_EQ(verdict.area_exits, 0) << verdict.summary();
  EXPECT_EQ(verdict.area_steps_outside, 60 * static_cast<int>(config.uavs.size()));
  EXPECT_GT(verdict.area_steps_returning, 0) << verdict.summary();
  EXPECT_LT(verdict.area_steps_returning, verdict.area_steps_outside) << verdict.summary();
  EXPECT_FALSE(verdict.clean());
}

TEST(GeolocationRunChecker, AnExitTradedForAZoneThatAppearedIsAnEstimateJump) {
  // Target 2 is found near the west edge and its zone appears across UAV 0's only turn back:
  // each roll then either enters the zone or leaves the area (docs/stress.md, run 202). The
  // exit is counted by its cause, and the flight outside must be a return.
  const Scenario scenario = loadScenario(std::string(IGMPC_SOURCE_DIR) +
                                         "/tests/checker/scenarios/"
                                         "zone_appears_over_the_turn_back.textproto");
  const auto& config = std::get<GeolocationMissionConfig>(scenario.mission);
  const nlohmann::json run = nlohmann::json::parse(runRecordToJson(runGeolocationMission(config)));
  const Verdict verdict = checkGeolocationRun(run, missionSpecOf(config));
  EXPECT_EQ(verdict.area_exits,
            verdict.area_exits_by_cause[static_cast<int>(ZoneCause::kEstimateJump)])
      << verdict.summary();
  EXPECT_EQ(verdict.area_steps_outside, verdict.area_exits + verdict.area_steps_returning)
      << verdict.summary();
  EXPECT_TRUE(verdict.clean()) << verdict.summary();
  std::cout << "[ measured ] " << verdict.area_exits << " exit, " << verdict.area_steps_outside
            << " steps outside, " << verdict.area_steps_returning << " of them returning\n";
}

TEST(GeolocationRunChecker, LargerSafetyDistanceIsAZoneEntry) {
  GeolocationMissionConfig config = paperRun().config;
  config.safety_distance = 400.0;  // every zone grows over the UAVs' paths
  const Verdict verdict = checkGeolocationRun(paperRun().run, missionSpecOf(config));
  EXPECT_GT(
      verdict.zone_steps[0] + verdict.zone_steps[1] + verdict.zone_steps[2] + verdict.zone_steps[3],
      0)
      << verdict.summary();
  EXPECT_GT(verdict.deepest_zone_entry, 0.0);
}

TEST(GeolocationRunChecker, EntryNoRollOfTheFirstStepAvoidsIsTheStartsNotTrapped) {
  GeolocationMissionConfig config = paperMission(5);
  // Target 0's zone at the start (around its prior estimate, drawn from the seed).
  const nlohmann::json& zone = paperRun().run["initial_zones"][0];
  ASSERT_EQ(zone["target"].get<int>(), 0);
  const Eigen::Vector2d centre(zone["centre_x"].get<double>(), zone["centre_y"].get<double>());
  // UAV 0 1 m outside it, heading at its centre: every roll of step 0 enters.
  config.uavs[0].initial_pose.x = centre.x() + zone["radius"].get<double>() + 1.0;
  config.uavs[0].initial_pose.y = centre.y();
  config.uavs[0].initial_pose.heading = kPi;
  const nlohmann::json run = nlohmann::json::parse(runRecordToJson(runGeolocationMission(config)));
  const Verdict verdict = checkGeolocationRun(run, missionSpecOf(config));
  EXPECT_GE(verdict.zone_steps[static_cast<int>(ZoneCause::kStartInside)], 1) << verdict.summary();
  EXPECT_EQ(verdict.zone_steps[static_cast<int>(ZoneCause::kTrapped)], 0) << verdict.summary();
  EXPECT_EQ(verdict.zone_steps[static_cast<int>(ZoneCause::kAvoidable)], 0) << verdict.summary();
}

TEST(GeolocationRunChecker, DroppedObservationIsAFieldOfViewError) {
  nlohmann::json run = paperRun().run;
  ASSERT_FALSE(run["observations"].empty());
  run["observations"].erase(run["observations"].begin());
  const Verdict verdict = checkGeolocationRun(run, missionSpecOf(paperRun().config));
  EXPECT_GE(verdict.field_of_view_errors, 1);
  // The replay misses the observation's information too.
  EXPECT_GE(verdict.estimate_mismatches, 1);
}

TEST(GeolocationRunChecker, ObservationOutsideTheViewIsAnError) {
  nlohmann::json run = paperRun().run;
  nlohmann::json extra = run["observations"][0];
  // A target no UAV sees at step 1: count on at least one.
  for (int target = 0; target < 3; ++target) {
    extra["step"] = 1;
    extra["target"] = target;
    run["observations"].push_back(extra);
  }
  const Verdict verdict = checkGeolocationRun(run, missionSpecOf(paperRun().config));
  EXPECT_GE(verdict.field_of_view_errors, 1);
}

TEST(GeolocationRunChecker, ShiftedEstimateIsAMismatch) {
  nlohmann::json run = paperRun().run;
  run["targets"][1]["estimates"][3 * 20] =
      run["targets"][1]["estimates"][3 * 20].get<double>() + 1e-3;
  const Verdict verdict = checkGeolocationRun(run, missionSpecOf(paperRun().config));
  EXPECT_GE(verdict.estimate_mismatches, 1);
}

TEST(GeolocationRunChecker, NonFiniteNumberIsCounted) {
  nlohmann::json run = paperRun().run;
  run["targets"][0]["estimates"][3] = "NaN";
  const Verdict verdict = checkGeolocationRun(run, missionSpecOf(paperRun().config));
  EXPECT_GE(verdict.non_finite_numbers, 1);
  EXPECT_FALSE(verdict.clean());
}

TEST(GeolocationRunChecker, TargetsFoundDuringTheMissionAreReplayed) {
  GeolocationMissionConfig config = paperMission(30);
  for (GeolocationTargetConfig& target : config.targets) target.known_at_start = false;
  const nlohmann::json run = nlohmann::json::parse(runRecordToJson(runGeolocationMission(config)));
  const Verdict verdict = checkGeolocationRun(run, missionSpecOf(config));
  EXPECT_GT(verdict.observations, 0);
  EXPECT_EQ(verdict.estimate_mismatches, 0) << verdict.summary();
  EXPECT_EQ(verdict.field_of_view_errors, 0) << verdict.summary();
}

}  // namespace
}  // namespace igmpc::check
