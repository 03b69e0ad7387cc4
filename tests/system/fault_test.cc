// Faults the distributed runtime must survive (issue 7), with real processes over real Fast DDS
// in lockstep: an agent killed and restarted, an agent hung and resumed, the coordinator killed
// and restarted, and 30% packet loss. docs/reliability.md states what each proves.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <regex>
#include <string>
#include <thread>

#include "system_test_support.h"

namespace igmpc::system_test {
namespace {

constexpr int kSteps = 40;
/// The liveliness timeout every process gets [s]: a silent peer counts as gone after it.
constexpr double kLease = 2.0;
/// The robot whose agent is killed or hung (robot 1 sees the targets more often early on), and
/// the other.
constexpr int kVictim = 1;
constexpr int kOther = 0;
const std::string kVictimName = std::to_string(kVictim);
const std::string kOtherName = std::to_string(kOther);

std::string leaseFlags() {
  std::string flags;
  for (const char* process : {"--simulator-arg", "--coordinator-arg", "--agent-arg"}) {
    flags += std::string(" ") + process + " --liveliness-timeout " + process + " " +
             std::to_string(kLease);
  }
  return flags;
}

/// The largest N of the lines in `path` that `pattern` (one group: N) matches, or -1.
int lastNumber(const std::string& path, const std::regex& pattern) {
  const std::string text = readText(path);
  int last = -1;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern);
       it != std::sregex_iterator(); ++it) {
    last = std::max(last, std::stoi((*it)[1]));
  }
  return last;
}

int lastFusedStep(const std::string& log) {
  static const std::regex pattern("coordinator: step ([0-9]+) fused");
  return lastNumber(log, pattern);
}

int lastPublishedStep(const std::string& log) {
  static const std::regex pattern("agent [0-9]+: step ([0-9]+): published");
  return lastNumber(log, pattern);
}

/// Contributions plus detections an agent's log says it published.
long publishedInLog(const std::string& log) {
  static const std::regex pattern(
      "agent [0-9]+: step [0-9]+: published ([0-9]+) contributions and ([0-9]+) detections");
  const std::string text = readText(log);
  long total = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), pattern);
       it != std::sregex_iterator(); ++it) {
    total += std::stol((*it)[1]) + std::stol((*it)[2]);
  }
  return total;
}

/// Contributions plus detections an agent's report says it published.
long publishedInReport(const nlohmann::json& agent) {
  long total = 0;
  for (const nlohmann::json& step : agent.at("steps")) {
    total += step.at("contributions").get<long>() + step.at("detections").get<long>();
  }
  return total;
}

long fusedOf(const nlohmann::json& coordinator, int robot) {
  const nlohmann::json& fused = coordinator.at("fused_by_robot").at(std::to_string(robot));
  return fused.at("contributions").get<long>() + fused.at("detections").get<long>();
}

/// The paper mission launched with launch-local.sh in the background, debug logs on (the tests
/// follow progress in them), `external` processes left to the test. Ipopt refinement makes a
/// step last about 0.25 s, slow enough for a test to act at a chosen step.
class Mission {
 public:
  Mission(const std::string& name, const std::string& external)
      : dir(freshRunDir(name)),
        launch(sourceDir() + "/deploy/launch-local.sh " + scenario("geolocation_paper") +
                   " --bin " + binDir() + " --out " + dir + " --domain " +
                   std::to_string(testDomain()) + " --timeout 200 --log-level debug --refine ipopt --steps " +
                   std::to_string(kSteps) + leaseFlags() +
                   (external.empty() ? "" : " --external " + external),
               dir + "/launch.log") {}

  /// The command line launch-local.sh left for an external process.
  std::string command(const std::string& process) const {
    const std::string path = dir + "/" + process + ".command";
    EXPECT_TRUE(waitUntil([&] { return !readText(path).empty(); }, std::chrono::seconds(30)))
        << "no " << path << "\n" << launchLog(dir);
    std::string line = readText(path);
    while (!line.empty() && (line.back() == '\n' || line.back() == ' ')) line.pop_back();
    return line;
  }

  /// Stops the simulator for a moment, so every other process finishes what it was doing and
  /// waits for the next step; runs `fault` then. Short against the lease: nobody misses it.
  void whileQuiet(const std::function<void()>& fault) const {
    const int simulator = processRunning("igmpc-simulator", dir);
    ASSERT_GT(simulator, 0);
    ::kill(simulator, SIGSTOP);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    fault();
    ::kill(simulator, SIGCONT);
  }

  nlohmann::json json(const std::string& file) const { return readJson(dir + "/" + file); }

  std::string dir;
  ChildProcess launch;
};

TEST(Faults, AgentKilledAndRestartedCatchesUpAndNothingIsFusedTwice) {
  Mission mission("fault-agent-restart", "agent-" + kVictimName);
  const std::string command = mission.command("agent-" + kVictimName);
  auto first = std::make_unique<ChildProcess>(command, mission.dir + "/agent-" + kVictimName + "-first.log");
  ASSERT_TRUE(waitUntil([&] { return lastFusedStep(mission.dir + "/coordinator.log") >= 10; },
                        std::chrono::seconds(60)))
      << launchLog(mission.dir);
  double killed_at = 0.0;
  int died_after = 0;
  mission.whileQuiet([&] {
    first->signal(SIGKILL);
    killed_at = unixSeconds();
    EXPECT_EQ(first->wait(std::chrono::seconds(10)), 128 + SIGKILL);
    died_after = lastPublishedStep(mission.dir + "/agent-" + kVictimName + "-first.log");
  });
  // The others fly on without it for a while, then it comes back.
  ASSERT_TRUE(waitUntil(
      [&] { return lastFusedStep(mission.dir + "/coordinator.log") >= died_after + 6; },
      std::chrono::seconds(60)));
  ChildProcess second(command, mission.dir + "/agent-" + kVictimName + "-second.log");
  ASSERT_EQ(mission.launch.wait(std::chrono::seconds(150)), 0) << launchLog(mission.dir);
  ASSERT_EQ(second.wait(std::chrono::seconds(30)), 0) << readText(mission.dir + "/agent-" + kVictimName + "-second.log");

  const nlohmann::json coordinator = mission.json("coordinator.json");
  const nlohmann::json agent = mission.json("agent-" + kVictimName + ".json");
  EXPECT_TRUE(coordinator.at("completed").get<bool>());
  EXPECT_EQ(coordinator.at("steps_fused").get<int>(), kSteps);
  EXPECT_TRUE(agent.at("completed").get<bool>());
  EXPECT_GE(agent.at("joined_at_step").get<int>(), died_after + 6);
  // Nothing fused twice, nothing lost: what both lives published is exactly what was fused.
  EXPECT_EQ(coordinator.at("duplicates").get<int>(), 0);
  EXPECT_EQ(coordinator.at("gaps").get<int>(), 0);
  const long published =
      publishedInLog(mission.dir + "/agent-" + kVictimName + "-first.log") + publishedInReport(agent);
  EXPECT_GT(publishedInLog(mission.dir + "/agent-" + kVictimName + "-first.log"), 0);
  EXPECT_EQ(fusedOf(coordinator, kVictim), published);
  EXPECT_EQ(fusedOf(coordinator, kOther), publishedInReport(mission.json("agent-" + kOtherName + ".json")));
  // Noticed within the lease (plus a poll), then back.
  double lost_at = 0.0, back_at = 0.0;
  for (const nlohmann::json& event : coordinator.at("peer_events")) {
    if (event.at("robot").get<int>() != kVictim) continue;
    if (event.at("event") == "lost" && lost_at == 0.0) lost_at = event.at("unix_seconds");
    if (event.at("event") == "rejoined") back_at = event.at("unix_seconds");
  }
  ASSERT_GT(lost_at, 0.0) << coordinator.at("peer_events").dump();
  EXPECT_GE(lost_at - killed_at, kLease - 0.3);
  EXPECT_LE(lost_at - killed_at, kLease + 1.5);
  EXPECT_GT(back_at, lost_at);
  // Meanwhile its UAV held its roll and the other flew on its plans.
  EXPECT_GT(mission.json("simulator.json").at("missing_commands").get<int>(), 0);
  EXPECT_EQ(mission.json("agent-" + kOtherName + ".json").at("fallback_steps").get<int>(), 0);
  RecordProperty("loss_noticed_after_seconds", std::to_string(lost_at - killed_at));
  std::cout << "[ measured ] agent " << kVictim << " killed after step " << died_after << ", noticed after "
            << lost_at - killed_at << " s, rejoined at step " << agent.at("joined_at_step")
            << "; " << published << " contributions and detections published, "
            << fusedOf(coordinator, kVictim) << " fused\n";
}

TEST(Faults, HungAgentIsNoticedAndRejoinsWithWhatItSaw) {
  Mission mission("fault-agent-hung", "");
  ASSERT_TRUE(waitUntil([&] { return lastFusedStep(mission.dir + "/coordinator.log") >= 3; },
                        std::chrono::seconds(60)))
      << launchLog(mission.dir);
  const int agent = processRunning("igmpc-agent", "--robot " + kVictimName);
  ASSERT_GT(agent, 0);
  ::kill(agent, SIGSTOP);
  const double stopped_at = unixSeconds();
  std::this_thread::sleep_for(std::chrono::duration<double>(2.5 * kLease));
  ::kill(agent, SIGCONT);
  ASSERT_EQ(mission.launch.wait(std::chrono::seconds(150)), 0) << launchLog(mission.dir);

  const nlohmann::json coordinator = mission.json("coordinator.json");
  const nlohmann::json report = mission.json("agent-" + kVictimName + ".json");
  EXPECT_TRUE(coordinator.at("completed").get<bool>());
  EXPECT_TRUE(report.at("completed").get<bool>());
  EXPECT_GE(report.at("rejoins").get<int>(), 1);
  EXPECT_GT(report.at("skipped_steps").get<int>(), 0);
  // What it saw while hung was sent late and fused once; nothing twice.
  EXPECT_EQ(fusedOf(coordinator, kVictim), publishedInReport(report));
  EXPECT_GT(coordinator.at("late_samples").get<int>(), 0);
  EXPECT_EQ(coordinator.at("duplicates").get<int>(), 0);
  EXPECT_EQ(coordinator.at("gaps").get<int>(), 0);
  int lost = 0, rejoined = 0;
  double lost_at = 0.0;
  for (const nlohmann::json& event : coordinator.at("peer_events")) {
    if (event.at("robot").get<int>() != kVictim) continue;
    if (event.at("event") == "lost") {
      ++lost;
      lost_at = event.at("unix_seconds");
    }
    rejoined += event.at("event") == "rejoined" ? 1 : 0;
  }
  EXPECT_EQ(lost, 1) << coordinator.at("peer_events").dump();
  EXPECT_EQ(rejoined, 1);
  EXPECT_LE(lost_at - stopped_at, kLease + 1.5);
  for (const nlohmann::json& step : report.at("steps")) {
    EXPECT_TRUE(step.at("feasible").get<bool>()) << "step " << step.at("step");
  }
  std::cout << "[ measured ] hung for " << 2.5 * kLease << " s: noticed after "
            << lost_at - stopped_at << " s, " << report.at("skipped_steps")
            << " steps skipped, " << coordinator.at("late_samples")
            << " late samples fused\n";
}

TEST(Faults, RestartedCoordinatorRebuildsTheBeliefAndResumesPlanning) {
  Mission mission("fault-coordinator-restart", "coordinator");
  const std::string command = mission.command("coordinator");
  auto first = std::make_unique<ChildProcess>(command, mission.dir + "/coordinator-first.log");
  ASSERT_TRUE(
      waitUntil([&] { return lastFusedStep(mission.dir + "/coordinator-first.log") >= 10; },
                std::chrono::seconds(60)))
      << launchLog(mission.dir);
  int died_after = 0;
  mission.whileQuiet([&] {
    first->signal(SIGKILL);
    EXPECT_EQ(first->wait(std::chrono::seconds(10)), 128 + SIGKILL);
    died_after = lastFusedStep(mission.dir + "/coordinator-first.log");
  });
  // The agents fly their fallback for a few steps, then it comes back.
  ASSERT_TRUE(waitUntil(
      [&] { return lastPublishedStep(mission.dir + "/agent-1.log") >= died_after + 5; },
      std::chrono::seconds(60)));
  ChildProcess second(command, mission.dir + "/coordinator-second.log");
  ASSERT_EQ(mission.launch.wait(std::chrono::seconds(150)), 0) << launchLog(mission.dir);
  ASSERT_EQ(second.wait(std::chrono::seconds(30)), 0)
      << readText(mission.dir + "/coordinator-second.log");

  const nlohmann::json coordinator = mission.json("coordinator.json");
  EXPECT_TRUE(coordinator.at("completed").get<bool>());
  const int rebuilt_at = coordinator.at("rebuilt_at_step").get<int>();
  EXPECT_GE(rebuilt_at, died_after + 5);
  // The rebuilt belief holds every contribution and detection of the mission, each once.
  EXPECT_EQ(coordinator.at("duplicates").get<int>(), 0);
  EXPECT_EQ(coordinator.at("gaps").get<int>(), 0);
  int fallback_steps = 0;
  for (int robot : {0, 1}) {
    const nlohmann::json agent = mission.json("agent-" + std::to_string(robot) + ".json");
    EXPECT_EQ(fusedOf(coordinator, robot), publishedInReport(agent)) << "robot " << robot;
    fallback_steps += agent.at("fallback_steps").get<int>();
    for (const nlohmann::json& step : agent.at("steps")) {
      const int k = step.at("step").get<int>();
      EXPECT_TRUE(step.at("feasible").get<bool>()) << "robot " << robot << " step " << k;
      // Planning resumed within two steps of the restart.
      if (k >= rebuilt_at + 2 && k < kSteps) {
        EXPECT_FALSE(step.at("fallback").get<bool>()) << "robot " << robot << " step " << k;
      }
    }
  }
  EXPECT_GT(fallback_steps, 0);  // the agents flew their fallback meanwhile
  std::cout << "[ measured ] coordinator killed after step " << died_after
            << ", restarted at step " << rebuilt_at << ", rebuilt in "
            << coordinator.at("rebuild_seconds") << " s from "
            << coordinator.at("contributions_fused") << " contributions; " << fallback_steps
            << " fallback steps\n";
}

TEST(Faults, ThirtyPercentPacketLossChangesNoNumber) {
  const std::string in_process = freshRunDir("loss-in-process");
  const std::string distributed = freshRunDir("loss-distributed");
  ASSERT_EQ(runInProcess(scenario("geolocation_paper"), in_process, "--steps 12"), 0);
  const NamespacePair namespaces;
  ASSERT_TRUE(namespaces.error.empty()) << namespaces.error;
  for (const std::string& ns : {namespaces.core, namespaces.agents}) {
    const std::string error = NamespacePair::dropOutgoing(ns, 30);
    ASSERT_TRUE(error.empty()) << error;
  }
  ASSERT_EQ(launchLocal(scenario("geolocation_paper"), distributed, testDomain(),
                        "--steps 12 --network udp --core-netns " + namespaces.core +
                            " --agent-netns " + namespaces.agents),
            0)
      << launchLog(distributed);
  expectSameRun(in_process, distributed);
  // The loss was real: the rules counted their drops.
  for (const std::string& ns : {namespaces.core, namespaces.agents}) {
    EXPECT_GT(NamespacePair::droppedPackets(ns), 100) << ns;
  }
  std::cout << "[ measured ] packets dropped: core " << NamespacePair::droppedPackets(namespaces.core)
            << ", agents " << NamespacePair::droppedPackets(namespaces.agents) << "\n";
}

}  // namespace
}  // namespace igmpc::system_test
