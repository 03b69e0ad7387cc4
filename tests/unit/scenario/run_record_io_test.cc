// SPDX-License-Identifier: Apache-2.0
#include "igmpc/scenario/run_record_io.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "fresh_directory.h"
#include "igmpc/core/angles.h"
#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/scenario/scenario.h"

namespace igmpc {
namespace {

namespace fs = std::filesystem;
using test_support::freshDirectory;

/// A record full of doubles that print badly with too few digits.
MissionRecord awkwardRecord() {
  MissionRecord record;
  record.scenario = "awkward";
  record.mission = "geolocation";
  record.strategy = "mpc";
  record.horizon = 5;
  record.options = 3;
  record.seed = std::numeric_limits<std::uint64_t>::max();
  record.steps = 2;
  record.step_seconds = 0.1 + 0.2;
  record.matrix_kind = "information";
  record.objective_names = {"min_eig(information)", "min_eig(information)", "trace(information)"};
  record.objective_values = {1.0 / 3.0, 5e-324, std::numeric_limits<double>::max()};
  record.final_objective_name = "min_eig(information)";
  record.final_objective_value = -std::numeric_limits<double>::max();
  record.planning_seconds = {1.2345678901234567e-3, 2.0 / 3.0};
  record.horizon_steps = {5, 10};
  record.constraint_violations = 1;
  record.horizon_doublings = 2;
  record.planner_timeouts = 3;
  record.infeasible_steps = 4;
  record.refinements_tried = 5;
  record.refinements_accepted = 6;
  record.violations = {7, 8, 9, 10};
  record.violation_events.push_back(
      {1, RobotId(3), TargetId(0), ViolationCause::kEstimateJump, 1.0 / 3.0});
  record.violation_events.push_back({0, RobotId(8), std::nullopt, ViolationCause::kAvoidable, 2.5});
  record.deadline_seconds = {0.0, 0.1 + 0.2};
  record.deadline_met = {true, false};
  record.deadline_overrun_seconds = {0.0, 1.0 / 3.0};
  record.deadlines_missed = 1;
  record.unplanned_steps = {0, 1};
  record.missing_steps = {1};
  record.area_min_x = -1e18;
  record.area_min_y = -kPi;
  record.area_max_x = 1e18;
  record.area_max_y = std::nextafter(1.0, 2.0);
  record.robots.push_back(
      {RobotId(3),
       {{1.0 / 7.0, 2, 100, kPi / 3, -0.0}, {1, 2, 100, 4, 5}, {6, 7, 100, 8, 9}},
       {},
       {{0.1}, {-0.7}}});
  record.robots.push_back({RobotId(8),
                           {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}},
                           {{0.5, 0.5, 0.1}, {1, 1, 1}, {2, 2, 2}},
                           {{0.5, 0.1}, {0.5, -0.1}}});
  record.targets.push_back(
      {TargetId(0), {1, 2, 3}, {{}, {1.1, 2.2, 3.3}, {1e-300, 2, 3}}, {1, 0, 0, 0, 2, 0, 0, 0, 3}});
  record.targets.push_back({TargetId(9), {4, 5, 6}, {{}, {}, {}}, {}});
  record.observations.push_back({1, RobotId(3), TargetId(0), {0.01, -0.02}});
  record.observations.push_back({2, RobotId(8), TargetId(0), {123.456, 1e-17}});
  record.initial_zones.push_back({TargetId(0), 1.5, -2.5, 47.0 + 1.0 / 3.0});
  record.final_zones.push_back({TargetId(0), 1.25, -2.75, 10.000000000000002});
  record.intermediate_zones.push_back({1, {{TargetId(0), 1.375, -2.625, 20.0 + 1.0 / 7.0}}});
  return record;
}

/// Field-by-field, exact comparison (doubles with ==).
void expectSameRecord(const MissionRecord& actual, const MissionRecord& expected) {
  EXPECT_EQ(actual.scenario, expected.scenario);
  EXPECT_EQ(actual.mission, expected.mission);
  EXPECT_EQ(actual.strategy, expected.strategy);
  EXPECT_EQ(actual.horizon, expected.horizon);
  EXPECT_EQ(actual.options, expected.options);
  EXPECT_EQ(actual.seed, expected.seed);
  EXPECT_EQ(actual.steps, expected.steps);
  EXPECT_EQ(actual.step_seconds, expected.step_seconds);
  EXPECT_EQ(actual.matrix_kind, expected.matrix_kind);
  EXPECT_EQ(actual.objective_names, expected.objective_names);
  EXPECT_EQ(actual.objective_values, expected.objective_values);
  EXPECT_EQ(actual.final_objective_name, expected.final_objective_name);
  EXPECT_EQ(actual.final_objective_value, expected.final_objective_value);
  EXPECT_EQ(actual.planning_seconds, expected.planning_seconds);
  EXPECT_EQ(actual.horizon_steps, expected.horizon_steps);
  EXPECT_EQ(actual.constraint_violations, expected.constraint_violations);
  EXPECT_EQ(actual.horizon_doublings, expected.horizon_doublings);
  EXPECT_EQ(actual.planner_timeouts, expected.planner_timeouts);
  EXPECT_EQ(actual.infeasible_steps, expected.infeasible_steps);
  EXPECT_EQ(actual.refinements_tried, expected.refinements_tried);
  EXPECT_EQ(actual.refinements_accepted, expected.refinements_accepted);
  EXPECT_EQ(actual.violations.avoidable, expected.violations.avoidable);
  EXPECT_EQ(actual.violations.start_inside, expected.violations.start_inside);
  EXPECT_EQ(actual.violations.estimate_jump, expected.violations.estimate_jump);
  EXPECT_EQ(actual.violations.area, expected.violations.area);
  ASSERT_EQ(actual.violation_events.size(), expected.violation_events.size());
  for (std::size_t i = 0; i < actual.violation_events.size(); ++i) {
    const ViolationEvent& a = actual.violation_events[i];
    const ViolationEvent& e = expected.violation_events[i];
    EXPECT_EQ(a.step, e.step);
    EXPECT_EQ(a.robot, e.robot);
    EXPECT_EQ(a.target, e.target);
    EXPECT_EQ(a.cause, e.cause);
    EXPECT_EQ(a.depth, e.depth);
  }
  EXPECT_EQ(actual.deadline_seconds, expected.deadline_seconds);
  EXPECT_EQ(actual.deadline_met, expected.deadline_met);
  EXPECT_EQ(actual.deadline_overrun_seconds, expected.deadline_overrun_seconds);
  EXPECT_EQ(actual.deadlines_missed, expected.deadlines_missed);
  EXPECT_EQ(actual.unplanned_steps, expected.unplanned_steps);
  EXPECT_EQ(actual.missing_steps, expected.missing_steps);
  EXPECT_EQ(actual.area_min_x, expected.area_min_x);
  EXPECT_EQ(actual.area_min_y, expected.area_min_y);
  EXPECT_EQ(actual.area_max_x, expected.area_max_x);
  EXPECT_EQ(actual.area_max_y, expected.area_max_y);
  ASSERT_EQ(actual.robots.size(), expected.robots.size());
  for (std::size_t i = 0; i < actual.robots.size(); ++i) {
    EXPECT_EQ(actual.robots[i].id, expected.robots[i].id);
    EXPECT_EQ(actual.robots[i].poses, expected.robots[i].poses);
    EXPECT_EQ(actual.robots[i].estimated_poses, expected.robots[i].estimated_poses);
    EXPECT_EQ(actual.robots[i].controls, expected.robots[i].controls);
  }
  ASSERT_EQ(actual.targets.size(), expected.targets.size());
  for (std::size_t i = 0; i < actual.targets.size(); ++i) {
    EXPECT_EQ(actual.targets[i].id, expected.targets[i].id);
    EXPECT_EQ(actual.targets[i].truth, expected.targets[i].truth);
    EXPECT_EQ(actual.targets[i].estimates, expected.targets[i].estimates);
    EXPECT_EQ(actual.targets[i].final_matrix, expected.targets[i].final_matrix);
  }
  ASSERT_EQ(actual.observations.size(), expected.observations.size());
  for (std::size_t i = 0; i < actual.observations.size(); ++i) {
    EXPECT_EQ(actual.observations[i].step, expected.observations[i].step);
    EXPECT_EQ(actual.observations[i].robot, expected.observations[i].robot);
    EXPECT_EQ(actual.observations[i].target, expected.observations[i].target);
    EXPECT_EQ(actual.observations[i].values, expected.observations[i].values);
  }
  auto expectSameZones = [](const std::vector<ZoneRecord>& a, const std::vector<ZoneRecord>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].target, b[i].target);
      EXPECT_EQ(a[i].centre_x, b[i].centre_x);
      EXPECT_EQ(a[i].centre_y, b[i].centre_y);
      EXPECT_EQ(a[i].radius, b[i].radius);
    }
  };
  expectSameZones(actual.initial_zones, expected.initial_zones);
  expectSameZones(actual.final_zones, expected.final_zones);
  ASSERT_EQ(actual.intermediate_zones.size(), expected.intermediate_zones.size());
  for (std::size_t i = 0; i < actual.intermediate_zones.size(); ++i) {
    EXPECT_EQ(actual.intermediate_zones[i].step, expected.intermediate_zones[i].step);
    expectSameZones(actual.intermediate_zones[i].zones, expected.intermediate_zones[i].zones);
  }
}

TEST(RunRecordJson, RoundTripIsExactForAwkwardDoubles) {
  const MissionRecord record = awkwardRecord();
  const std::string json = runRecordToJson(record);
  expectSameRecord(runRecordFromJson(json, "test"), record);
}

/// The shipped paper mission, shortened to `steps` steps of horizon 2.
GeolocationMissionConfig shortPaperMission(int steps) {
  Scenario scenario =
      loadScenario(std::string(IGMPC_SCENARIOS_DIR) + "/geolocation_paper.textproto");
  GeolocationMissionConfig mission = std::get<GeolocationMissionConfig>(scenario.mission);
  mission.steps = steps;
  mission.planner.horizon = 2;
  return mission;
}

TEST(RunRecordJson, RoundTripIsExactForARealMission) {
  const MissionRecord record = runGeolocationMission(shortPaperMission(4));
  const std::string json = runRecordToJson(record);
  const MissionRecord back = runRecordFromJson(json, "test");
  expectSameRecord(back, record);
  EXPECT_EQ(runRecordToJson(back), json);
}

TEST(RunRecordJson, AVersion3RecordWithoutIntermediateZonesStillReads) {
  MissionRecord record = awkwardRecord();
  std::string json = runRecordToJson(record);
  const std::size_t field = json.find(",\"intermediate_zones\":[");
  ASSERT_NE(field, std::string::npos) << json;
  json.erase(field, json.find("]}]", field) + 3 - field);  // the whole list of one snapshot
  ASSERT_EQ(json.find("intermediate_zones"), std::string::npos) << json;
  const std::size_t version = json.find("\"version\":4");
  ASSERT_NE(version, std::string::npos) << json;
  json.replace(version, 11, "\"version\":3");
  record.intermediate_zones.clear();
  expectSameRecord(runRecordFromJson(json, "old"), record);
}

TEST(RunRecordJson, UsesSnakeCaseNamesAndPrintsEveryField) {
  MissionRecord record;
  record.mission = "splam";
  const std::string json = runRecordToJson(record);
  EXPECT_NE(json.find("\"final_objective_value\":0"), std::string::npos) << json;
  EXPECT_NE(json.find("\"constraint_violations\":0"), std::string::npos) << json;
  EXPECT_NE(json.find("\"planning_seconds\":[]"), std::string::npos) << json;
  EXPECT_EQ(json.find("finalObjectiveValue"), std::string::npos) << json;
}

TEST(RunRecordJson, WritesMatricesAsFlatRowMajorLists) {
  const std::string json = runRecordToJson(awkwardRecord());
  EXPECT_NE(json.find("\"pose_size\":3,\"poses\":[0,0,0,1,1,1,2,2,2]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"has_estimate\":[false,true,true]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"final_matrix_rows\":3,\"final_matrix\":[1,0,0,0,2,0,0,0,3]"),
            std::string::npos)
      << json;
}

TEST(RunRecordJson, WithoutTimingDropsPlanningSeconds) {
  MissionRecord first = awkwardRecord();
  MissionRecord second = awkwardRecord();
  second.planning_seconds = {9.0, 8.0};
  second.deadline_met = {false, false};
  second.deadline_overrun_seconds = {8.7, 7.7};
  second.deadlines_missed = 2;
  const std::string json = runRecordToJson(first, /*include_timing=*/false);
  EXPECT_EQ(json, runRecordToJson(second, /*include_timing=*/false));
  EXPECT_NE(runRecordToJson(first), runRecordToJson(second));
  EXPECT_TRUE(runRecordFromJson(json, "test").planning_seconds.empty());
  EXPECT_NE(json.find("\"planning_seconds\":[]"), std::string::npos);
  // The deadline's outcomes are timing too; the budgets are not.
  const MissionRecord back = runRecordFromJson(json, "test");
  EXPECT_TRUE(back.deadline_met.empty());
  EXPECT_TRUE(back.deadline_overrun_seconds.empty());
  EXPECT_EQ(back.deadlines_missed, 0);
  EXPECT_EQ(back.deadline_seconds, first.deadline_seconds);
}

TEST(RunRecordJson, RecordsWhetherEachStepsDeadlineWasMet) {
  GeolocationMissionConfig mission = shortPaperMission(3);
  const MissionRecord unbounded = runGeolocationMission(mission);
  ASSERT_EQ(unbounded.deadline_seconds.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(unbounded.deadline_seconds[k], 0.0);  // none
    EXPECT_TRUE(unbounded.deadline_met[k]);
    EXPECT_EQ(unbounded.deadline_overrun_seconds[k], 0.0);
  }
  EXPECT_EQ(unbounded.deadlines_missed, 0);
  // A budget no planning call can meet (1 ns): every step is late, by its planning time less it.
  mission.planner.deadline_seconds = 1e-9;
  const MissionRecord late = runGeolocationMission(mission);
  EXPECT_EQ(late.deadlines_missed, 3);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(late.deadline_seconds[k], 1e-9);
    EXPECT_FALSE(late.deadline_met[k]);
    EXPECT_EQ(late.deadline_overrun_seconds[k], late.planning_seconds[k] - 1e-9);
  }
  const MissionRecord back = runRecordFromJson(runRecordToJson(late), "test");
  EXPECT_EQ(back.deadline_overrun_seconds, late.deadline_overrun_seconds);
}

TEST(RunRecordJson, RaggedRowsCannotBeWritten) {
  MissionRecord record = awkwardRecord();
  record.robots[0].poses[1].pop_back();
  EXPECT_THROW(runRecordToJson(record), InvalidArgument);
}

TEST(RunRecordJson, BadJsonNamesTheSource) {
  try {
    runRecordFromJson("{\"version\":1,\"colour\":\"red\"}", "runs/x/run.json");
    FAIL() << "an unknown field was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()).rfind("runs/x/run.json: not a run record: ", 0), 0u)
        << error.what();
  }
  try {
    runRecordFromJson("{\"version\":5}", "runs/x/run.json");
    FAIL() << "another version was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(),
                 "runs/x/run.json: version: must be 1 to 4 (the run.json formats this igmpc "
                 "reads), got 5");
  }
  // Version 1 (no violation causes) is still read.
  EXPECT_EQ(runRecordFromJson("{\"version\":1}", "old").violations.avoidable, 0);
}

TEST(RunRecordJson, InconsistentSizesAreRejected) {
  std::string json = runRecordToJson(awkwardRecord());
  const std::string from = "\"pose_size\":3";
  json.replace(json.find(from), from.size(), "\"pose_size\":4");
  EXPECT_THROW(runRecordFromJson(json, "test"), std::runtime_error);
}

/// The message runRecordToJson throws for `record`, or "" if it writes it.
std::string refusalOf(const MissionRecord& record) {
  try {
    runRecordToJson(record);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

TEST(RunRecordJson, NonFiniteNumberIsRefusedNamingItsFieldAndStep) {
  EXPECT_EQ(refusalOf(awkwardRecord()), "");
  MissionRecord record = awkwardRecord();
  record.targets[0].estimates[2][1] = std::nan("");
  EXPECT_EQ(refusalOf(record),
            "run record of awkward: targets[0] (target 0).estimates[1] at step 2 is NaN; not "
            "written (the computation broke down: see the ranges in docs/scenarios.md)");
  record = awkwardRecord();
  record.objective_values[2] = std::numeric_limits<double>::infinity();
  EXPECT_NE(refusalOf(record).find(": objective_values at step 2 is infinite;"), std::string::npos)
      << refusalOf(record);
  record = awkwardRecord();
  record.robots[1].poses[1][2] = -std::numeric_limits<double>::infinity();
  EXPECT_NE(refusalOf(record).find(": robots[1] (robot 8).poses[2] at step 1 is infinite;"),
            std::string::npos)
      << refusalOf(record);
  record = awkwardRecord();
  record.observations[1].values[0] = std::nan("");
  EXPECT_NE(
      refusalOf(record).find(": observations[1] (robot 8, target 0, step 2).values[0] is NaN;"),
      std::string::npos)
      << refusalOf(record);
}

TEST(RunRecordJson, MatrixWithANegativeEigenvalueIsRefused) {
  MissionRecord record = awkwardRecord();
  // Symmetric, eigenvalues 1, 2 and -42.6 (what a 1e-9 m prior gave): not an information matrix.
  record.targets[0].final_matrix = {1, 0, 0, 0, 2, 0, 0, 0, -42.6};
  EXPECT_EQ(refusalOf(record),
            "run record of awkward: targets[0] (target 0).final_matrix has the eigenvalue "
            "-42.600000, but an information matrix has none below 0; not written (the "
            "computation lost its precision: see the ranges in docs/scenarios.md)");
  // Rounding far below the matrix's scale is not a negative eigenvalue.
  record.targets[0].final_matrix = {1, 0, 0, 0, 2, 0, 0, 0, -1e-15};
  EXPECT_EQ(refusalOf(record), "");
}

TEST(RunRecordFile, RefusedRecordLeavesNoFile) {
  const fs::path directory = freshDirectory("run_record_refused");
  MissionRecord record = awkwardRecord();
  record.step_seconds = std::nan("");
  EXPECT_THROW(writeRunRecord(record, (directory / "run.json").string()), std::runtime_error);
  EXPECT_TRUE(fs::is_empty(directory));
  fs::remove_all(directory);
}

TEST(RunRecordFile, WriteThenReadGivesTheSameRecordAndLeavesNoTemporaryFile) {
  const fs::path directory = freshDirectory("run_record_file");
  const std::string path = (directory / "run.json").string();
  writeRunRecord(awkwardRecord(), path);
  MissionRecord changed = awkwardRecord();
  changed.steps = 99;
  writeRunRecord(changed, path);  // Replaces the first file whole.
  expectSameRecord(readRunRecord(path), changed);
  int files = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory)) {
    ++files;
    EXPECT_EQ(entry.path().filename(), "run.json");
  }
  EXPECT_EQ(files, 1);
  fs::remove_all(directory);
}

TEST(RunRecordFile, AMissingFolderIsCreatedAndOneThatCannotBeThrowsNamingThePath) {
  const fs::path directory =
      fs::temp_directory_path() / ("igmpc_run_record_folders_" + std::to_string(::getpid()));
  fs::remove_all(directory);
  writeRunRecord(awkwardRecord(), (directory / "new" / "folder" / "run.json").string());
  EXPECT_TRUE(fs::exists(directory / "new" / "folder" / "run.json"));
  // A folder where a file is: nothing can be created there.
  const std::string blocked = (directory / "new" / "folder" / "run.json" / "run.json").string();
  try {
    writeRunRecord(awkwardRecord(), blocked);
    FAIL() << "writing under a file succeeded";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()).rfind(blocked + ": cannot create its folder: ", 0), 0u)
        << error.what();
  }
  fs::remove_all(directory);
}

TEST(RunRecordFile, ReadingAMissingFileThrowsNamingIt) {
  try {
    readRunRecord("/nonexistent/run.json");
    FAIL() << "reading a missing file succeeded";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "/nonexistent/run.json: cannot open: No such file or directory");
  }
}

}  // namespace
}  // namespace igmpc
