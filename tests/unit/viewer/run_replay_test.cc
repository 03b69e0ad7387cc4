// SPDX-License-Identifier: Apache-2.0
#include "igmpc/viewer/run_replay.h"

#include <gtest/gtest.h>

#include "igmpc/core/error.h"
#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/viewer/view_json.h"
#include "paper_mission.h"

namespace igmpc::viewer {
namespace {

MissionRecord paperRecord(int steps) { return runGeolocationMission(test::paperMissionOf(steps)); }

TEST(RunReplay, EveryStepOfTheRecordIsReplayedWithItsPosesEstimatesAndObjective) {
  const MissionRecord record = paperRecord(12);
  const RunReplay replay(record, "run.json");
  ASSERT_EQ(replay.steps().size(), 13u);
  MissionView view(replay.layout());
  for (std::size_t k = 0; k < replay.steps().size(); ++k) {
    replay.apply(k, view);
    EXPECT_EQ(view.takeCompletedSteps(), std::vector<int>{static_cast<int>(k)});
  }
  for (std::size_t r = 0; r < record.robots.size(); ++r) {
    for (int k = 0; k <= 12; ++k) {
      const UavPose pose = *view.pose(record.robots[r].id, k);
      EXPECT_EQ(pose.x, record.robots[r].poses[k][0]);
      EXPECT_EQ(pose.heading, record.robots[r].poses[k][3]);
    }
  }
  EXPECT_EQ(objectiveJson(view, 7)["value"], record.objective_values[7]);
  // Ellipses only where the record holds the matrix: the last step.
  const nlohmann::json last = targetEstimatesJson(view, 12);
  ASSERT_FALSE(last["targets"].empty());
  EXPECT_FALSE(last["targets"][0]["ellipse"].is_null());
  EXPECT_TRUE(targetEstimatesJson(view, 11)["targets"][0]["ellipse"].is_null());
}

TEST(RunReplay, EachStepShowsTheLatestRecordedZoneSnapshot) {
  const MissionRecord record = paperRecord(12);
  ASSERT_FALSE(record.intermediate_zones.empty());
  const RunReplay replay(record, "run.json");
  const ZonesAtStep& first = record.intermediate_zones.front();
  const auto radius = [&](int step) { return replay.steps()[step].estimate.zones.at(0).radius; };
  EXPECT_EQ(radius(0), record.initial_zones.at(0).radius);
  EXPECT_EQ(radius(first.step - 1), record.initial_zones.at(0).radius);
  EXPECT_EQ(radius(first.step), first.zones.at(0).radius);
  EXPECT_EQ(radius(12), record.final_zones.at(0).radius);
}

TEST(RunReplay, RefusesSplamAndShortRecordsNamingTheFileAndField) {
  MissionRecord record = paperRecord(3);
  record.objective_values.pop_back();
  try {
    RunReplay replay(record, "runs/x/run.json");
    FAIL() << "a short objective_values was accepted";
  } catch (const InvalidArgument& error) {
    EXPECT_NE(std::string(error.what()).find("runs/x/run.json: objective_values holds 3"),
              std::string::npos)
        << error.what();
  }
  record = paperRecord(3);
  record.mission = "splam";
  EXPECT_THROW(RunReplay(record, "run.json"), InvalidArgument);
}

}  // namespace
}  // namespace igmpc::viewer
