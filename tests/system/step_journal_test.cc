// SPDX-License-Identifier: Apache-2.0
// The step journals a restarted process takes its mission up from (runtime::StepJournal, the
// coordinator's CoordinatorJournal): what a kill, a hand edit or another mission leaves in the
// file is never read as a step, and nothing is lost.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "igmpc/runtime/step_journal.h"
#include "services/coordinator/coordinator_journal.h"

namespace igmpc::runtime {
namespace {

constexpr std::uint64_t kMission = 0x1234abcd5678ef00ULL;

std::string freshPath(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("igmpc_journal_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return (dir / "journal.jsonl").string();
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void appendRaw(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::app | std::ios::binary) << bytes;
}

TEST(StepJournal, ResumedItReadsBackEveryStepAndALaterLineOfAStepWins) {
  const std::string path = freshPath("resume");
  {
    StepJournal journal(path, "coordinator", kMission, false);
    journal.append(0, R"({"a":0})");
    journal.append(1, R"({"a":1})");
    journal.append(1, R"({"a":"again"})");
    EXPECT_EQ(journal.failedWrites(), 0);
  }
  const StepJournal resumed(path, "coordinator", kMission, true);
  ASSERT_EQ(resumed.steps().size(), 2u);
  EXPECT_EQ(resumed.steps().at(0), R"({"a":0})");
  EXPECT_EQ(resumed.steps().at(1), R"({"a":"again"})");
}

TEST(StepJournal, ALastLineCutByAKillIsIgnoredAndTheNextStepDoesNotGlueOntoIt) {
  const std::string path = freshPath("cut");
  {
    StepJournal journal(path, "simulator", kMission, false);
    journal.append(0, R"({"a":0})");
  }
  appendRaw(path, R"(1 {"a":)");  // the kill came in the middle of step 1's line
  {
    StepJournal resumed(path, "simulator", kMission, true);
    ASSERT_EQ(resumed.steps().size(), 1u);
    resumed.append(1, R"({"a":1})");
    resumed.append(2, R"({"a":2})");
  }
  const StepJournal again(path, "simulator", kMission, true);
  ASSERT_EQ(again.steps().size(), 3u) << readText(path);
  EXPECT_EQ(again.steps().at(1), R"({"a":1})");
  EXPECT_EQ(again.steps().at(2), R"({"a":2})");
  EXPECT_EQ(readText(path).find(R"({"a":1 )"), std::string::npos) << readText(path);
}

TEST(StepJournal, AnUnreadableLineIsIgnoredAndTheLinesAroundItKept) {
  const std::string path = freshPath("unreadable");
  {
    StepJournal journal(path, "coordinator", kMission, false);
    journal.append(0, R"({"a":0})");
  }
  appendRaw(path, "not a step\n-3 {}\n7\n");
  {
    StepJournal resumed(path, "coordinator", kMission, true);
    resumed.append(1, R"({"a":1})");
  }
  const StepJournal again(path, "coordinator", kMission, true);
  ASSERT_EQ(again.steps().size(), 2u) << readText(path);
  EXPECT_TRUE(again.steps().contains(0));
  EXPECT_TRUE(again.steps().contains(1));
}

TEST(StepJournal, AnotherMissionsJournalIsSetAsideNotOverwritten) {
  const std::string path = freshPath("other");
  {
    StepJournal journal(path, "coordinator", kMission, false);
    journal.append(0, R"({"a":0})");
  }
  const std::string before = readText(path);
  for (const bool resume : {true, false}) {
    std::filesystem::remove(path + ".other-mission");
    std::ofstream(path, std::ios::binary) << before;
    const StepJournal other(path, "coordinator", kMission + 1, resume);
    EXPECT_TRUE(other.steps().empty());
    EXPECT_EQ(readText(path + ".other-mission"), before) << "resume " << resume;
    EXPECT_EQ(readText(path).find(R"({"a":0})"), std::string::npos);
  }
}

TEST(StepJournal, AWriteThatFailsIsCounted) {
  StepJournal journal(freshPath("fails") + ".d/no/such/folder/journal.jsonl", "simulator", kMission,
                      false);
  journal.append(0, "{}");
  EXPECT_GE(journal.failedWrites(), 1);
}

}  // namespace
}  // namespace igmpc::runtime

namespace igmpc::runtime {
namespace {

TEST(CoordinatorJournal, AStepRecordRoundTripsExactlyAndAnUnparsableStepIsIgnored) {
  const std::string path = runtime::freshPath("coordinator");
  GeolocationStepRecord step;
  step.step = 4;
  step.poses = {{1.0 / 3.0, -2e-17, 100.25, 0.1, -0.2}};
  step.next_poses = {{5.5, 6.5, 100.0, 3.141592653589793, 0.35}};
  CameraObservation observation;
  observation.step = 5;
  observation.robot = RobotId(0);
  observation.target = TargetId(2);
  observation.measurement = {0.123456789012345678, -1.0e-300};
  step.observations = {observation};
  step.planning = {0.0125, 5, 2, false, true, true, false};
  step.budget_seconds = 1.5;
  {
    CoordinatorJournal journal(path, runtime::kMission, false);
    journal.append(step);
  }
  runtime::appendRaw(path, "5 {\"poses\": [[1, 2\n");  // JSON cut inside a line that is whole
  const CoordinatorJournal resumed(path, runtime::kMission, true);
  ASSERT_EQ(resumed.steps().size(), 1u);
  const GeolocationStepRecord& back = resumed.steps().at(4);
  EXPECT_EQ(back.step, 4);
  ASSERT_EQ(back.poses.size(), 1u);
  EXPECT_EQ(back.poses[0].x, step.poses[0].x);
  EXPECT_EQ(back.poses[0].y, step.poses[0].y);
  EXPECT_EQ(back.next_poses[0].heading, step.next_poses[0].heading);
  ASSERT_EQ(back.observations.size(), 1u);
  EXPECT_EQ(back.observations[0].measurement, observation.measurement);
  EXPECT_EQ(back.observations[0].target.value, 2);
  EXPECT_EQ(back.planning.horizon_steps, 5);
  EXPECT_TRUE(back.planning.infeasible);
  EXPECT_EQ(back.budget_seconds, 1.5);
}

}  // namespace
}  // namespace igmpc::runtime
