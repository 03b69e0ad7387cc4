// SPDX-License-Identifier: Apache-2.0
// Faults the distributed runtime must survive (issue 7), with real processes over real Fast DDS
// in lockstep: an agent killed and restarted, an agent hung and resumed, the coordinator killed
// and restarted, a partition and a restart soak (packet loss, delay, duplication and reordering:
// datagram_fault_test.cc). docs/reliability.md states what each proves.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <regex>
#include <string>
#include <thread>

#include "system_test_support.h"

// Built with AddressSanitizer (deploy/sanitize.sh uses clang; GCC defines __SANITIZE_ADDRESS__).
#if defined(__SANITIZE_ADDRESS__)
#define IGMPC_HAS_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define IGMPC_HAS_ADDRESS_SANITIZER 1
#endif
#endif
#ifndef IGMPC_HAS_ADDRESS_SANITIZER
#define IGMPC_HAS_ADDRESS_SANITIZER 0
#endif

namespace igmpc::system_test {
namespace {

constexpr int kSteps = 40;
/// The liveliness timeout every process gets [s]: a silent peer counts as gone after it.
constexpr double kLease = 2.0;
/// Loss is noticed between two plans: up to the longest (Ipopt) planning step of the mission
/// late, plus a heartbeat period and a poll [s] (planning is slower under a sanitizer or load).
double planSlack(const nlohmann::json& coordinator) {
  double longest = 0.0;
  for (const nlohmann::json& seconds : coordinator.at("planning_wall_seconds")) {
    longest = std::max(longest, seconds.get<double>());
  }
  return longest + 0.5;
}
/// The robot whose agent is killed or hung (robot 1 sees the targets more often early on), and
/// the other.
constexpr int kVictim = 1;
constexpr int kOther = 0;
const std::string kVictimName = std::to_string(kVictim);
const std::string kOtherName = std::to_string(kOther);

std::string leaseFlags(double lease) {
  std::string flags;
  for (const char* process : {"--simulator-arg", "--coordinator-arg", "--agent-arg"}) {
    flags += std::string(" ") + process + " --liveliness-timeout " + process + " " +
             std::to_string(lease);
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

int lastSimulatedStep(const std::string& log) {
  static const std::regex pattern("simulator: step ([0-9]+) published");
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
  Mission(const std::string& name, const std::string& external, int steps = kSteps,
          double lease = kLease, const std::string& flags = "")
      : dir(freshRunDir(name)),
        launch(sourceDir() + "/deploy/launch-local.sh " + scenario("geolocation_paper") +
                   " --bin " + binDir() + " --out " + dir + " --domain " +
                   std::to_string(testDomain()) +
                   " --timeout 600 --log-level debug --refine ipopt --steps " +
                   std::to_string(steps) + leaseFlags(lease) + " " + flags +
                   (external.empty() ? "" : " --external " + external),
               dir + "/launch.log") {}

  /// The command line launch-local.sh left for an external process.
  std::string command(const std::string& process) const {
    const std::string path = dir + "/" + process + ".command";
    EXPECT_TRUE(waitUntil([&] { return !readText(path).empty(); }, std::chrono::seconds(30)))
        << "no " << path << "\n"
        << launchLog(dir);
    std::string line = readText(path);
    while (!line.empty() && (line.back() == '\n' || line.back() == ' ')) line.pop_back();
    return line;
  }

  /// Stops the simulator for a moment, so every other process finishes what it was doing and
  /// waits for the next step; runs `fault` then. Short against the lease: nobody misses it.
  void whileQuiet(const std::function<void()>& fault) const {
    const int simulator = processRunning("igmpc-simulator", {dir});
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
  // Over UDP: a process started after a SIGKILL over shared memory can find its peers' ports
  // reset by the dead one's zombie port (Fast DDS 2.9.1; docs/reliability.md, known problems).
  // 120 steps: without the killed agent each step waits for nobody, and with refinement's stall
  // rule 40 steps ended before the restarted agent had joined (it joined at the last step).
  constexpr int kRestartSteps = IGMPC_HAS_ADDRESS_SANITIZER ? kSteps : 120;
  Mission mission("fault-agent-restart", "agent-" + kVictimName, kRestartSteps, kLease,
                  "--network udp");
  const std::string command = mission.command("agent-" + kVictimName);
  auto first =
      std::make_unique<ChildProcess>(command, mission.dir + "/agent-" + kVictimName + "-first.log");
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
  ASSERT_TRUE(
      waitUntil([&] { return lastFusedStep(mission.dir + "/coordinator.log") >= died_after + 6; },
                std::chrono::seconds(60)));
  ChildProcess second(command, mission.dir + "/agent-" + kVictimName + "-second.log");
  ASSERT_EQ(mission.launch.wait(std::chrono::seconds(150)), 0) << launchLog(mission.dir);
  ASSERT_EQ(second.wait(std::chrono::seconds(30)), 0)
      << readText(mission.dir + "/agent-" + kVictimName + "-second.log");

  const nlohmann::json coordinator = mission.json("coordinator.json");
  const nlohmann::json agent = mission.json("agent-" + kVictimName + ".json");
  EXPECT_TRUE(coordinator.at("completed").get<bool>());
  EXPECT_EQ(coordinator.at("steps_fused").get<int>(), kRestartSteps);
  EXPECT_TRUE(agent.at("completed").get<bool>());
  EXPECT_GE(agent.at("joined_at_step").get<int>(), died_after + 6);
  // Nothing fused twice, nothing lost: what both lives published is exactly what was fused.
  EXPECT_EQ(coordinator.at("duplicates").get<int>(), 0);
  EXPECT_EQ(coordinator.at("gaps").get<int>(), 0);
  const long published = publishedInLog(mission.dir + "/agent-" + kVictimName + "-first.log") +
                         publishedInReport(agent);
  EXPECT_GT(publishedInLog(mission.dir + "/agent-" + kVictimName + "-first.log"), 0);
  EXPECT_EQ(fusedOf(coordinator, kVictim), published);
  EXPECT_EQ(fusedOf(coordinator, kOther),
            publishedInReport(mission.json("agent-" + kOtherName + ".json")));
  // Noticed within the lease (plus a poll), then back.
  double lost_at = 0.0, back_at = 0.0;
  for (const nlohmann::json& event : coordinator.at("peer_events")) {
    if (event.at("robot").get<int>() != kVictim) continue;
    if (event.at("event") == "lost" && lost_at == 0.0) lost_at = event.at("unix_seconds");
    if (event.at("event") == "rejoined") back_at = event.at("unix_seconds");
  }
  ASSERT_GT(lost_at, 0.0) << coordinator.at("peer_events").dump();
  EXPECT_GE(lost_at - killed_at, kLease - 0.3);
  EXPECT_LE(lost_at - killed_at, kLease + planSlack(coordinator));
  EXPECT_GT(back_at, lost_at);
  // Meanwhile its UAV held its roll and the other flew on its plans.
  EXPECT_GT(mission.json("simulator.json").at("missing_commands").get<int>(), 0);
  EXPECT_EQ(mission.json("agent-" + kOtherName + ".json").at("fallback_steps").get<int>(), 0);
  RecordProperty("loss_noticed_after_seconds", std::to_string(lost_at - killed_at));
  std::cout << "[ measured ] agent " << kVictim << " killed after step " << died_after
            << ", noticed after " << lost_at - killed_at << " s, rejoined at step "
            << agent.at("joined_at_step") << "; " << published
            << " contributions and detections published, " << fusedOf(coordinator, kVictim)
            << " fused\n";
}

TEST(Faults, StoppedSimulatorIsWaitedOutAndTheRunIsTheFaultFreeOne) {
  // Issue 23: the simulator stopped (SIGSTOP) in lockstep used to find every agent silent on
  // resuming (it had heard nothing while stopped), and flew the rest of the mission without
  // their commands; a stop just past the DDS lease deadlocked. Three stops, at three steps, on a
  // loaded machine (two busy processes on two cores): past the liveliness timeout, past the DDS
  // participant lease (its peers drop it and it rejoins), and long enough for every peer to
  // declare it lost. Lockstep must wait each out and go on as if nothing happened.
  const std::string in_process = freshRunDir("fault-simulator-stop-in-process");
  ASSERT_EQ(runInProcess(scenario("geolocation_paper"), in_process,
                         "--refine ipopt --steps " + std::to_string(kSteps)),
            0);
  Mission mission("fault-simulator-stop", "");
  const std::string simulator_log = mission.dir + "/simulator.log";
  const std::string busy = "sh -c 'while :; do :; done'";
  ChildProcess load_one(busy, mission.dir + "/load-1.log");
  ChildProcess load_two(busy, mission.dir + "/load-2.log");
  std::string stops;
  for (const auto& [step, seconds] : {std::pair{8, 3.0}, std::pair{16, 12.0}, std::pair{24, 5.0}}) {
    ASSERT_TRUE(waitUntil([&, step = step] { return lastSimulatedStep(simulator_log) >= step; },
                          std::chrono::seconds(120)))
        << launchLog(mission.dir);
    const int simulator = processRunning("igmpc-simulator", {mission.dir});
    ASSERT_GT(simulator, 0);
    const int stopped_at = lastSimulatedStep(simulator_log);
    ::kill(simulator, SIGSTOP);
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    ::kill(simulator, SIGCONT);
    stops += " " + std::to_string(seconds) + " s after step " + std::to_string(stopped_at) + ";";
  }
  load_one.signal(SIGKILL);
  load_two.signal(SIGKILL);
  ASSERT_EQ(mission.launch.wait(std::chrono::seconds(300)), 0) << launchLog(mission.dir);
  const nlohmann::json simulator = mission.json("simulator.json");
  EXPECT_EQ(simulator.at("missing_commands").get<int>(), 0);
  EXPECT_EQ(simulator.at("fallback_commands").get<int>(), 0);
  expectSameRun(in_process, mission.dir);
  std::cout << "[ measured ] simulator stopped" << stops << " stall rejoins "
            << simulator.at("messages").at("stall_rejoins") << ", missing commands "
            << simulator.at("missing_commands") << "\n";
}

TEST(Faults, RestartedSimulatorGoesOnFromItsJournalAndTheRunIsTheFaultFreeOne) {
  // Issue 23: a simulator killed and restarted used to start the world again at step 0 (a new
  // truth; the others dropped its samples, one step per 120 s timeout, no run.json). Restarted
  // without its journal it must refuse; with it, replay the world to where it was and go on, so
  // that the run is the fault-free one.
  const std::string in_process = freshRunDir("fault-simulator-restart-in-process");
  ASSERT_EQ(runInProcess(scenario("geolocation_paper"), in_process,
                         "--refine ipopt --steps " + std::to_string(kSteps)),
            0);
  // Over UDP, as the other restarts (shared-memory zombie ports after a SIGKILL).
  Mission mission("fault-simulator-restart", "simulator", kSteps, kLease, "--network udp");
  const std::string command = mission.command("simulator");
  auto first = std::make_unique<ChildProcess>(command, mission.dir + "/simulator-first.log");
  ASSERT_TRUE(
      waitUntil([&] { return lastSimulatedStep(mission.dir + "/simulator-first.log") >= 10; },
                std::chrono::seconds(60)))
      << launchLog(mission.dir);
  first->signal(SIGKILL);
  ASSERT_EQ(first->wait(std::chrono::seconds(10)), 128 + SIGKILL);
  const int died_after = lastSimulatedStep(mission.dir + "/simulator-first.log");
  const std::string journal = mission.dir + "/simulator-journal.jsonl";
  std::filesystem::rename(journal, journal + ".away");
  ChildProcess refused(command, mission.dir + "/simulator-refused.log");
  EXPECT_EQ(refused.wait(std::chrono::seconds(90)), 2)
      << readText(mission.dir + "/simulator-refused.log");
  EXPECT_NE(readText(mission.dir + "/simulator-refused.log").find("would mix two worlds"),
            std::string::npos)
      << readText(mission.dir + "/simulator-refused.log");
  std::filesystem::rename(journal + ".away", journal);
  ChildProcess second(command, mission.dir + "/simulator-second.log");
  ASSERT_EQ(mission.launch.wait(std::chrono::seconds(200)), 0) << launchLog(mission.dir);
  ASSERT_EQ(second.wait(std::chrono::seconds(60)), 0)
      << readText(mission.dir + "/simulator-second.log");
  const nlohmann::json simulator = mission.json("simulator.json");
  EXPECT_TRUE(simulator.at("completed").get<bool>());
  EXPECT_EQ(simulator.at("missing_commands").get<int>(), 0);
  EXPECT_EQ(simulator.at("poses").size(), static_cast<std::size_t>(kSteps + 1));
  expectSameRun(in_process, mission.dir);
  std::cout << "[ measured ] simulator killed after step " << died_after
            << "; without its journal the restart refused; with it the run is the fault-free "
               "one\n";
}

TEST(Faults, RestartedSplamSimulatorRefusesToStartTheWorldAgain) {
  // Issue 23: the SPLAM simulator keeps no journal, so a restart into a SPLAM mission under way
  // must refuse (exit 2, saying why) rather than start the world again at step 0 under an agent
  // that is past it.
  const std::string dir = freshRunDir("fault-splam-simulator-restart");
  ChildProcess launch(
      sourceDir() + "/deploy/launch-local.sh " + scenario("splam_paper") + " --bin " + binDir() +
          " --out " + dir + " --domain " + std::to_string(testDomain()) +
          " --timeout 300 --log-level debug --network udp --steps 1000 --external simulator",
      dir + "/launch.log");
  const std::string path = dir + "/simulator.command";
  ASSERT_TRUE(waitUntil([&] { return !readText(path).empty(); }, std::chrono::seconds(30)))
      << launchLog(dir);
  std::string command = readText(path);
  while (!command.empty() && (command.back() == '\n' || command.back() == ' ')) command.pop_back();
  auto first = std::make_unique<ChildProcess>(command, dir + "/simulator-first.log");
  ASSERT_TRUE(waitUntil([&] { return lastSimulatedStep(dir + "/simulator-first.log") >= 5; },
                        std::chrono::seconds(60)))
      << readText(dir + "/simulator-first.log") << launchLog(dir);
  first->signal(SIGKILL);
  ASSERT_EQ(first->wait(std::chrono::seconds(10)), 128 + SIGKILL);
  const int died_after = lastSimulatedStep(dir + "/simulator-first.log");
  ChildProcess refused(command, dir + "/simulator-refused.log");
  EXPECT_EQ(refused.wait(std::chrono::seconds(90)), 2) << readText(dir + "/simulator-refused.log");
  const std::string said = readText(dir + "/simulator-refused.log");
  EXPECT_NE(said.find("cannot go on from there"), std::string::npos) << said;
  EXPECT_EQ(said.find("step 1 published"), std::string::npos) << said;
  launch.signal(SIGTERM);
  EXPECT_NE(launch.wait(std::chrono::seconds(60)), 0);
  std::cout << "[ measured ] SPLAM simulator killed after step " << died_after
            << "; its restart refused\n";
}

TEST(Faults, SecondAgentForOneRobotRefusesToStartAndChangesNothing) {
  // Issue 23: a second `igmpc-agent --robot 1` started mid-mission (without --secure, which
  // refuses it by its permissions) used to join and send its own camera's contributions under
  // robot 1's sequence numbers (889 numbers of run.json changed). It must refuse to start, and
  // the mission must be the in-process one.
  const std::string in_process = freshRunDir("fault-rival-in-process");
  ASSERT_EQ(runInProcess(scenario("geolocation_paper"), in_process,
                         "--refine ipopt --steps " + std::to_string(kSteps)),
            0);
  Mission mission("fault-rival", "agent-" + kVictimName);
  const std::string command = mission.command("agent-" + kVictimName);
  ChildProcess first(command, mission.dir + "/agent-" + kVictimName + ".log");
  ASSERT_TRUE(waitUntil([&] { return lastFusedStep(mission.dir + "/coordinator.log") >= 5; },
                        std::chrono::seconds(60)))
      << launchLog(mission.dir);
  // The same command line (another camera would be another seed: it must not matter), writing
  // its files elsewhere.
  const std::string rival_dir = freshRunDir("fault-rival-second");
  std::string rival_command = command;
  const std::string out_flag = "--out " + mission.dir;
  const std::size_t at = rival_command.find(out_flag);
  ASSERT_NE(at, std::string::npos) << rival_command;
  rival_command.replace(at, out_flag.size(), "--out " + rival_dir);
  ChildProcess rival(rival_command, rival_dir + "/agent.log");
  EXPECT_EQ(rival.wait(std::chrono::seconds(60)), 2) << readText(rival_dir + "/agent.log");
  EXPECT_NE(readText(rival_dir + "/agent.log").find("already flown by another live agent"),
            std::string::npos)
      << readText(rival_dir + "/agent.log");
  ASSERT_EQ(mission.launch.wait(std::chrono::seconds(150)), 0) << launchLog(mission.dir);
  ASSERT_EQ(first.wait(std::chrono::seconds(30)), 0);
  expectSameRun(in_process, mission.dir);
  const nlohmann::json coordinator = mission.json("coordinator.json");
  EXPECT_EQ(coordinator.at("duplicates").get<int>(), 0);
  std::cout << "[ measured ] the second agent refused; rival heartbeats ignored by the "
               "coordinator: "
            << coordinator.at("rival_processes")
            << ", by the simulator: " << mission.json("simulator.json").at("rival_processes")
            << "\n";
}

/// The DDS participant lease of deploy/fastdds_profiles.xml [s]: a participant silent for this
/// long is removed by its peers, and must be discovered again.
constexpr double kDdsLease = 10.0;

/// A copy of deploy/fastdds_profiles.xml (in a run folder of its own, `name`) whose participant
/// lease is `lease` s instead of kDdsLease; for launch-local.sh's --qos.
std::string profilesWithLease(const std::string& name, int lease) {
  const std::string path = freshRunDir(name) + "/profiles.xml";
  std::string profiles = readText(sourceDir() + "/deploy/fastdds_profiles.xml");
  const std::string from =
      "<leaseDuration><sec>" + std::to_string(static_cast<int>(kDdsLease)) + "</sec>";
  EXPECT_NE(profiles.find(from), std::string::npos) << "no lease of " << kDdsLease << " s";
  const std::string to = "<leaseDuration><sec>" + std::to_string(lease) + "</sec>";
  for (std::size_t at; (at = profiles.find(from)) != std::string::npos;) {
    profiles.replace(at, from.size(), to);
  }
  std::ofstream(path) << profiles;
  return path;
}

/// Stops the victim agent (SIGSTOP) once step 3 is fused, until the others have flown on at
/// least 3 steps without it and at least `min_hang` seconds have passed (not a fixed time: a step
/// takes longer under load or a sanitizer), resumes it (SIGCONT) and checks that it was noticed,
/// rejoined, and that what it saw while hung was fused once. `max_hang`: the longest wait [s].
/// `dds_lease`: every process's DDS participant lease [s].
void expectHungAgentRejoins(const std::string& name, double min_hang, int max_hang, int steps,
                            int dds_lease) {
  // Paced (20 Hz at most): otherwise, once the victim is lost, a step can take 5 ms, and a
  // mission of any length the tests can afford ended during the hang (1495 steps in 8 s).
  Mission mission(
      name, "", steps, kLease,
      "--simulator-arg --min-step-seconds --simulator-arg 0.05 " +
          (dds_lease == kDdsLease ? "" : "--qos " + profilesWithLease(name + "-qos", dds_lease)));
  ASSERT_TRUE(waitUntil([&] { return lastFusedStep(mission.dir + "/coordinator.log") >= 3; },
                        std::chrono::seconds(60)))
      << launchLog(mission.dir);
  const int agent = processRunning("igmpc-agent", {mission.dir, "--robot " + kVictimName + " "});
  ASSERT_GT(agent, 0);
  ::kill(agent, SIGSTOP);
  const double stopped_at = unixSeconds();
  // The simulator logs a step just after publishing it: read the log once that line is surely
  // written, so no step the agent received before it stopped is missed. Three steps more: the
  // agent checks whether it is behind before each step, and what was published while it was
  // stopped may take a moment to arrive after it resumes (under a sanitizer, with 2 steps, the
  // newest clock came only after the agent had already taken the next step from history).
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const int stopped_in_step = lastSimulatedStep(mission.dir + "/simulator.log");
  const bool flew_on = waitUntil(
      [&] {
        return unixSeconds() - stopped_at >= min_hang &&
               lastSimulatedStep(mission.dir + "/simulator.log") >= stopped_in_step + 3;
      },
      std::chrono::seconds(max_hang));
  const double hung_for = unixSeconds() - stopped_at;
  ::kill(agent, SIGCONT);
  ASSERT_TRUE(flew_on) << "the mission did not go on without the hung agent\n"
                       << launchLog(mission.dir);
  // Steps take 0.25 s in Release, 2-3 s under AddressSanitizer: the 100 steps of the past-lease
  // mission then take about 250 s.
  ASSERT_EQ(mission.launch.wait(std::chrono::seconds(400)), 0) << launchLog(mission.dir);

  const nlohmann::json coordinator = mission.json("coordinator.json");
  const nlohmann::json report = mission.json("agent-" + kVictimName + ".json");
  EXPECT_TRUE(coordinator.at("completed").get<bool>());
  EXPECT_TRUE(report.at("completed").get<bool>());
  // The others flew on without its commands.
  EXPECT_GT(mission.json("simulator.json").at("missing_commands").get<int>(), 0);
  // On resuming it found itself behind and skipped to the current step. Under AddressSanitizer
  // only 3 or 4 steps pass during the hang, and the agent may instead replay them from the
  // history its readers still get (poses, observations and the last 4 plans), sending late
  // commands: the same information reaches the coordinator either way.
  if (!IGMPC_HAS_ADDRESS_SANITIZER) {
    EXPECT_GE(report.at("rejoins").get<int>(), 1);
    EXPECT_GT(report.at("skipped_steps").get<int>(), 0);
  }
  // What it saw while hung was sent late and fused once; nothing twice.
  EXPECT_EQ(fusedOf(coordinator, kVictim), publishedInReport(report));
  EXPECT_GT(coordinator.at("late_samples").get<int>(), 0);
  EXPECT_EQ(coordinator.at("gaps").get<int>(), 0);
  int lost = 0, rejoined = 0;
  double lost_at = 0.0, rejoined_at = 0.0;
  for (const nlohmann::json& event : coordinator.at("peer_events")) {
    if (event.at("robot").get<int>() != kVictim) continue;
    if (event.at("event") == "lost") {
      ++lost;
      lost_at = event.at("unix_seconds");
    }
    if (event.at("event") == "rejoined") {
      ++rejoined;
      rejoined_at = event.at("unix_seconds");
    }
  }
  EXPECT_EQ(lost, 1) << coordinator.at("peer_events").dump();
  EXPECT_EQ(rejoined, 1);
  EXPECT_LE(lost_at - stopped_at, kLease + planSlack(coordinator));
  // Fast DDS dropped the hung agent's participant exactly when the hang outlasted its lease.
  // Past the lease the agent also found itself stalled, and rejoined as a new participant whose
  // writers wrote its durable history again: the coordinator refused those as duplicates.
  const long dropped = coordinator.at("messages").at("participants_dropped").get<long>();
  const nlohmann::json& agent_discovery = report.at("messages");
  const long stall_rejoins = agent_discovery.at("stall_rejoins").get<long>();
  const long republished = agent_discovery.at("republished").get<long>();
  const long duplicates = coordinator.at("duplicates").get<long>();
  if (hung_for > dds_lease + 1.0) {
    EXPECT_EQ(dropped, 1);
    EXPECT_EQ(stall_rejoins, 1);
    EXPECT_GT(republished, 0);
    EXPECT_GT(duplicates, 0);
    EXPECT_LE(duplicates, republished);
  } else if (hung_for < dds_lease - 1.0) {
    EXPECT_EQ(dropped, 0);
    EXPECT_EQ(stall_rejoins, 0);
    EXPECT_EQ(duplicates, 0);
  }
  for (const nlohmann::json& step : report.at("steps")) {
    const int k = step.at("step").get<int>();
    EXPECT_TRUE(step.at("feasible").get<bool>()) << "step " << k;
    // Planned for again by the end: the coordinator and the agent hear each other.
    if (k >= steps - 5 && k < steps) {
      EXPECT_FALSE(step.at("fallback").get<bool>()) << "step " << k;
    }
  }
  std::cout << "[ measured ] hung for " << hung_for << " s: noticed after " << lost_at - stopped_at
            << " s, rejoined " << rejoined_at - stopped_at - hung_for << " s after SIGCONT, "
            << report.at("skipped_steps") << " steps skipped, " << coordinator.at("late_samples")
            << " late samples fused, " << report.at("fallback_steps")
            << " fallback steps; DDS participants dropped: " << dropped << " by the coordinator, "
            << report.at("messages").at("participants_dropped") << " by the agent; "
            << stall_rejoins << " stall rejoins, " << republished << " samples written again, "
            << duplicates << " refused as duplicates\n";
}

// Hung for at least 2.5 liveliness timeouts, well within the DDS participant lease.
TEST(Faults, HungAgentIsNoticedAndRejoinsWithWhatItSaw) {
  // Within a DDS lease of 30 s (announced every 2 s, so no peer drops it within 25 s). 200
  // steps of at least 50 ms: the hang (5 s) skips about 100. Under AddressSanitizer a step takes
  // 2-3 s: 40 are plenty.
  expectHungAgentRejoins("fault-agent-hung", 2.5 * kLease, 25,
                         IGMPC_HAS_ADDRESS_SANITIZER ? 40 : 200, 30);
}

// Hung past the DDS participant lease: every peer drops its participant. Once resumed, the agent
// finds itself stalled past its lease and rejoins as a new participant (new shared-memory ports:
// its peers may hold the old ones as broken), which every peer discovers.
TEST(Faults, AgentHungPastTheDdsLeaseIsDiscoveredAgainAndRejoins) {
  // 500 steps of at least 50 ms: the hang (13 s) skips about 260.
  expectHungAgentRejoins("fault-agent-hung-past-lease", kDdsLease + 3.0, 20,
                         IGMPC_HAS_ADDRESS_SANITIZER ? 100 : 500, kDdsLease);
}

TEST(Faults, RestartedCoordinatorRebuildsTheBeliefAndResumesPlanning) {
  // Over UDP, as the agent restart (shared-memory zombie ports after a SIGKILL).
  Mission mission("fault-coordinator-restart", "coordinator", kSteps, kLease, "--network udp");
  const std::string command = mission.command("coordinator");
  auto first = std::make_unique<ChildProcess>(command, mission.dir + "/coordinator-first.log");
  ASSERT_TRUE(waitUntil([&] { return lastFusedStep(mission.dir + "/coordinator-first.log") >= 10; },
                        std::chrono::seconds(60)))
      << launchLog(mission.dir);
  int died_after = 0;
  mission.whileQuiet([&] {
    first->signal(SIGKILL);
    EXPECT_EQ(first->wait(std::chrono::seconds(10)), 128 + SIGKILL);
    died_after = lastFusedStep(mission.dir + "/coordinator-first.log");
  });
  // The agents fly their fallback for a few steps, then it comes back.
  ASSERT_TRUE(
      waitUntil([&] { return lastPublishedStep(mission.dir + "/agent-1.log") >= died_after + 5; },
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

  // The record holds every step (issue 23: it used to start at the restart, pose k being step
  // k + 11): the first life's steps read back from its journal, the steps nobody planned from
  // the durable poses and observations, each pose the simulator's truth of its step.
  const nlohmann::json record = mission.json("run.json");
  const nlohmann::json truth = mission.json("simulator.json").at("poses");
  ASSERT_EQ(truth.size(), static_cast<std::size_t>(kSteps + 1));
  EXPECT_EQ(record.at("objective_values").size(), static_cast<std::size_t>(kSteps + 1));
  EXPECT_EQ(record.value("missing_steps", nlohmann::json::array()).size(), 0u);
  for (std::size_t r = 0; r < record.at("robots").size(); ++r) {
    const nlohmann::json& poses = record.at("robots").at(r).at("poses");
    ASSERT_EQ(poses.size(), static_cast<std::size_t>(5 * (kSteps + 1))) << "robot " << r;
    for (int k = 0; k <= kSteps; ++k) {
      for (int c = 0; c < 5; ++c) {
        EXPECT_NEAR(poses.at(5 * k + c).get<double>(), truth.at(k).at(r).at(c).get<double>(), 1e-9)
            << "robot " << r << " step " << k << " component " << c;
      }
    }
  }
  // Not planned centrally: the steps between the kill and the restart, and only those.
  const nlohmann::json unplanned = record.value("unplanned_steps", nlohmann::json::array());
  EXPECT_GT(unplanned.size(), 0u);
  for (const nlohmann::json& step : unplanned) {
    EXPECT_GT(step.get<int>(), died_after - 1);
    EXPECT_LT(step.get<int>(), rebuilt_at);
  }
  EXPECT_EQ(record.at("planning_seconds").size(), static_cast<std::size_t>(kSteps));
  EXPECT_EQ(run(binDir() + "/igmpc report " + mission.dir + "/run.json --out " + mission.dir +
                " >" + mission.dir + "/report.log 2>&1"),
            0)
      << readText(mission.dir + "/report.log");
  std::cout << "[ measured ] record: " << record.at("objective_values").size()
            << " objective values, unplanned steps " << unplanned.dump() << "\n";
  std::cout << "[ measured ] coordinator killed after step " << died_after << ", restarted at step "
            << rebuilt_at << ", rebuilt in " << coordinator.at("rebuild_seconds") << " s from "
            << coordinator.at("contributions_fused") << " contributions; " << fallback_steps
            << " fallback steps\n";
}

/// `igmpc run` of the mission the Mission class launches (Ipopt, kSteps) in folder `name`.
std::string faultFreeRefinedRun(const std::string& name) {
  const std::string dir = freshRunDir(name);
  EXPECT_EQ(runInProcess(scenario("geolocation_paper"), dir,
                         "--refine ipopt --steps " + std::to_string(kSteps)),
            0);
  return dir;
}

/// What the agents of a mission with a standby coordinator flew: every step on a plan (no
/// fallback), after `standby_from` + 1 on the standby's (the primary died or hung at
/// `standby_from` or just after it), the run equal to the fault-free `reference`. Before, either
/// coordinator's: the standby's when its plan came first while the primary's heartbeat had not
/// yet said it joined (in lockstep the same plan).
void expectStandbyTookOver(const Mission& mission, const std::string& reference, int standby_from) {
  for (int robot : {0, 1}) {
    const nlohmann::json agent = mission.json("agent-" + std::to_string(robot) + ".json");
    EXPECT_EQ(agent.at("fallback_steps").get<int>(), 0) << "robot " << robot;
    for (const nlohmann::json& step : agent.at("steps")) {
      const int k = step.at("step").get<int>();
      if (k == kSteps) continue;  // the last step is observed, not flown
      EXPECT_FALSE(step.at("fallback").get<bool>()) << "robot " << robot << " step " << k;
      // Once the standby took over, the agents stay with it.
      if (k > standby_from + 1) {
        EXPECT_TRUE(step.at("standby_plan").get<bool>()) << "robot " << robot << " step " << k;
      }
    }
    EXPECT_GE(agent.at("standby_plans").get<int>(), kSteps - standby_from - 2) << "robot " << robot;
  }
  // The standby's record is the fault-free run's.
  expectSameRun(reference, mission.dir + "/standby");
}

TEST(Faults, KilledCoordinatorIsReplacedByItsStandbyWithoutAGapAndRejoinsAsTheStandby) {
  const std::string reference = faultFreeRefinedRun("fault-standby-reference-kill");
  // Over UDP, as the coordinator restart (shared-memory zombie ports after a SIGKILL).
  Mission mission("fault-standby-kill", "coordinator", kSteps, kLease, "--network udp --standby");
  const std::string command = mission.command("coordinator");
  auto first = std::make_unique<ChildProcess>(command, mission.dir + "/coordinator-first.log");
  ASSERT_TRUE(waitUntil([&] { return lastFusedStep(mission.dir + "/coordinator-first.log") >= 10; },
                        std::chrono::seconds(60)))
      << launchLog(mission.dir);
  first->signal(SIGKILL);
  EXPECT_EQ(first->wait(std::chrono::seconds(10)), 128 + SIGKILL);
  const int died_after = lastFusedStep(mission.dir + "/coordinator-first.log");
  // The old primary comes back a few steps later: it rebuilds, and follows as the standby.
  ASSERT_TRUE(
      waitUntil([&] { return lastPublishedStep(mission.dir + "/agent-1.log") >= died_after + 5; },
                std::chrono::seconds(60)))
      << launchLog(mission.dir);
  ChildProcess second(command, mission.dir + "/coordinator-second.log");
  ASSERT_EQ(mission.launch.wait(std::chrono::seconds(150)), 0) << launchLog(mission.dir);
  ASSERT_EQ(second.wait(std::chrono::seconds(30)), 0)
      << readText(mission.dir + "/coordinator-second.log");

  const nlohmann::json restarted = mission.json("coordinator.json");
  EXPECT_TRUE(restarted.at("completed").get<bool>());
  EXPECT_GE(restarted.at("rebuilt_at_step").get<int>(), died_after + 5);
  const nlohmann::json standby = mission.json("standby/coordinator.json");
  EXPECT_TRUE(standby.at("completed").get<bool>());
  EXPECT_EQ(standby.at("duplicates").get<int>(), 0);
  EXPECT_EQ(standby.at("gaps").get<int>(), 0);
  EXPECT_EQ(standby.at("incomplete_fusions").get<int>(), 0);
  expectStandbyTookOver(mission, reference, died_after);
  std::cout << "[ measured ] coordinator killed after step " << died_after << ", restarted at step "
            << restarted.at("rebuilt_at_step") << "; the standby planned on, 0 fallback steps\n";
}

TEST(Faults, HungCoordinatorIsReplacedByItsStandbyWithoutAGap) {
  const std::string reference = faultFreeRefinedRun("fault-standby-reference-hang");
  Mission mission("fault-standby-hang", "coordinator", kSteps, kLease, "--network udp --standby");
  ChildProcess primary(mission.command("coordinator"), mission.dir + "/coordinator.log");
  ASSERT_TRUE(waitUntil([&] { return lastFusedStep(mission.dir + "/coordinator.log") >= 10; },
                        std::chrono::seconds(60)))
      << launchLog(mission.dir);
  primary.signal(SIGSTOP);
  const int hung_after = lastFusedStep(mission.dir + "/coordinator.log");
  ASSERT_EQ(mission.launch.wait(std::chrono::seconds(150)), 0) << launchLog(mission.dir);
  primary.signal(SIGKILL);
  primary.wait(std::chrono::seconds(10));
  expectStandbyTookOver(mission, reference, hung_after);
  // The hung primary wrote no record: launch-local.sh took the standby's as the mission's.
  expectSameRun(reference, mission.dir);
  std::cout << "[ measured ] coordinator hung after step " << hung_after
            << "; the standby planned on, 0 fallback steps\n";
}

TEST(Faults, CoordinatorRestartedWithoutItsJournalMarksTheStepsItCannotRecover) {
  // A coordinator restarted elsewhere (its journal gone) long after it died: the durable topics
  // keep the last 64 poses and observations per UAV, so the first steps cannot be recovered.
  // The record must say so, and `igmpc report` refuse it unless asked.
  constexpr int kLongSteps = 80;
  Mission mission("fault-coordinator-no-journal", "coordinator", kLongSteps, kLease,
                  "--network udp");
  const std::string command = mission.command("coordinator");
  auto first = std::make_unique<ChildProcess>(command, mission.dir + "/coordinator-first.log");
  ASSERT_TRUE(waitUntil([&] { return lastFusedStep(mission.dir + "/coordinator-first.log") >= 4; },
                        std::chrono::seconds(60)))
      << launchLog(mission.dir);
  mission.whileQuiet([&] {
    first->signal(SIGKILL);
    EXPECT_EQ(first->wait(std::chrono::seconds(10)), 128 + SIGKILL);
  });
  ASSERT_TRUE(waitUntil([&] { return lastPublishedStep(mission.dir + "/agent-1.log") >= 72; },
                        std::chrono::seconds(120)));
  std::filesystem::remove(mission.dir + "/coordinator-journal.jsonl");
  ChildProcess second(command, mission.dir + "/coordinator-second.log");
  ASSERT_EQ(mission.launch.wait(std::chrono::seconds(150)), 0) << launchLog(mission.dir);
  ASSERT_EQ(second.wait(std::chrono::seconds(30)), 0)
      << readText(mission.dir + "/coordinator-second.log");
  const int rebuilt_at = mission.json("coordinator.json").at("rebuilt_at_step").get<int>();
  const nlohmann::json record = mission.json("run.json");
  EXPECT_EQ(record.at("objective_values").size(), static_cast<std::size_t>(kLongSteps + 1));
  const nlohmann::json missing = record.value("missing_steps", nlohmann::json::array());
  ASSERT_GT(missing.size(), 0u) << "restarted at step " << rebuilt_at;
  EXPECT_EQ(missing.front().get<int>(), 0);
  // Only what the history no longer held: at most the steps 64 or more before the restart.
  EXPECT_LE(missing.back().get<int>(), rebuilt_at - 63);
  const std::string report = binDir() + "/igmpc report " + mission.dir + "/run.json --out " +
                             mission.dir + " >" + mission.dir + "/report.log 2>&1";
  EXPECT_EQ(run(report), 2) << readText(mission.dir + "/report.log");
  EXPECT_NE(readText(mission.dir + "/report.log").find("are missing"), std::string::npos)
      << readText(mission.dir + "/report.log");
  EXPECT_EQ(run(binDir() + "/igmpc report --allow-gaps " + mission.dir + "/run.json --out " +
                mission.dir + " >" + mission.dir + "/report.log 2>&1"),
            0)
      << readText(mission.dir + "/report.log");
  std::cout << "[ measured ] coordinator restarted at step " << rebuilt_at
            << " without its journal: missing steps " << missing.front() << "-" << missing.back()
            << " (" << missing.size() << ")\n";
}

TEST(Faults, PartitionedAgentFliesItsFallbackAndItsContributionsAreFusedAfterHealing) {
  // Namespace 0: the simulator and agent 0; 1: the coordinator; 2: agent 1. The cut is between
  // 2 and 1 only: agent 1 still gets its pose and camera (the simulator stands for them).
  const SwitchedNamespaces net(3);
  ASSERT_TRUE(net.error.empty()) << net.error;
  constexpr int kPartitionSteps = 100;
  Mission mission("fault-partition", "agent-" + kVictimName, kPartitionSteps, kLease,
                  "--network udp --core-netns " + net.names[0] + " --coordinator-netns " +
                      net.names[1] + " --agent-netns " + net.names[0]);
  std::string command = mission.command("agent-" + kVictimName);
  const std::string core_prefix = "ip netns exec " + net.names[0];
  ASSERT_EQ(command.rfind(core_prefix, 0), 0u) << command;
  command = "ip netns exec " + net.names[2] + command.substr(core_prefix.size());
  ChildProcess victim(command, mission.dir + "/agent-" + kVictimName + ".log");
  ASSERT_TRUE(waitUntil([&] { return lastFusedStep(mission.dir + "/coordinator.log") >= 8; },
                        std::chrono::seconds(90)))
      << launchLog(mission.dir);
  ASSERT_EQ(net.cut(2, 1), "");
  const double cut_at = unixSeconds();
  std::this_thread::sleep_for(std::chrono::seconds(10));
  ASSERT_EQ(net.heal(2), "");
  ASSERT_EQ(mission.launch.wait(std::chrono::seconds(300)), 0) << launchLog(mission.dir);
  ASSERT_EQ(victim.wait(std::chrono::seconds(30)), 0);

  const nlohmann::json coordinator = mission.json("coordinator.json");
  const nlohmann::json agent = mission.json("agent-" + kVictimName + ".json");
  EXPECT_TRUE(coordinator.at("completed").get<bool>());
  EXPECT_TRUE(agent.at("completed").get<bool>());
  // Cut off, it flew its fallback, within every constraint.
  EXPECT_GT(agent.at("fallback_steps").get<int>(), 0);
  for (const nlohmann::json& step : agent.at("steps")) {
    EXPECT_TRUE(step.at("feasible").get<bool>()) << "step " << step.at("step");
  }
  // Everything it sent, during the partition too, was fused once after healing.
  EXPECT_EQ(fusedOf(coordinator, kVictim), publishedInReport(agent));
  EXPECT_EQ(coordinator.at("gaps").get<int>(), 0);
  double lost_at = 0.0, back_at = 0.0;
  for (const nlohmann::json& event : coordinator.at("peer_events")) {
    if (event.at("robot").get<int>() != kVictim) continue;
    if (event.at("event") == "lost" && lost_at == 0.0) lost_at = event.at("unix_seconds");
    if (event.at("event") == "rejoined" && lost_at > 0.0 && back_at == 0.0) {
      back_at = event.at("unix_seconds");
    }
  }
  ASSERT_GT(lost_at, 0.0) << coordinator.at("peer_events").dump();
  EXPECT_LE(lost_at - cut_at, kLease + planSlack(coordinator));
  EXPECT_GT(back_at - cut_at, 10.0);  // not before the heal
  EXPECT_GT(back_at, lost_at);
  std::cout << "[ measured ] partition of 10 s: noticed after " << lost_at - cut_at << " s, back "
            << back_at - cut_at << " s after the cut; " << agent.at("fallback_steps")
            << " fallback steps; " << fusedOf(coordinator, kVictim) << " samples fused ("
            << coordinator.at("late_samples") << " late, " << coordinator.at("duplicates")
            << " duplicates refused)\n";
}

/// Resident memory of process `pid` [KiB], or -1.
long residentKib(int pid) {
  const std::string status = readText("/proc/" + std::to_string(pid) + "/status");
  const std::size_t at = status.find("VmRSS:");
  return at == std::string::npos ? -1 : std::stol(status.substr(at + 6));
}

TEST(Faults, AgentRestartSoakLeavesSharedMemoryAndMemoryFlat) {
  // A restart takes 1-2 s here: the suite runs 40; IGMPC_SOAK_RESTARTS=200 runs the 200
  // (docs/reliability.md has both measured).
  const char* restarts_variable = std::getenv("IGMPC_SOAK_RESTARTS");
  const int kRestarts = restarts_variable != nullptr ? std::atoi(restarts_variable) : 40;
  ASSERT_GE(kRestarts, 20) << "IGMPC_SOAK_RESTARTS";
  const int kWarmUp = 10;  // restarts before the baseline (allocators and caches settle)
  // The other agent is hung for the whole soak, with leases and timeouts longer than the soak:
  // the mission holds at one step, so memory measures the restarts, not the mission's length.
  constexpr double kLongLease = 1000.0;
  // The hung agent talks over UDP only: a participant starting while a shared-memory peer is
  // hung resets that peer's port, which leaves it deaf once resumed (docs/reliability.md). The
  // restarted lives use shared memory with the simulator and the coordinator.
  // The DDS participant lease too: a process hung past its lease is dropped by its peers and
  // rejoins as a new participant when it resumes (the past-lease test); that is not what the
  // soak measures.
  const std::string qos = profilesWithLease("fault-restart-soak-qos", 3600);
  Mission mission("fault-restart-soak", "agent-" + kVictimName + " --external agent-" + kOtherName,
                  kSteps, kLongLease,
                  "--qos " + qos +
                      " --simulator-arg --command-timeout --simulator-arg 1000"
                      " --coordinator-arg --contribution-timeout --coordinator-arg 1000");
  const std::string command = mission.command("agent-" + kVictimName);
  std::string other_command = mission.command("agent-" + kOtherName);
  const std::size_t network = other_command.find("--network shm");
  ASSERT_NE(network, std::string::npos) << other_command;
  other_command.replace(network, 13, "--network udp");
  ChildProcess other_agent(other_command, mission.dir + "/agent-" + kOtherName + ".log");
  const int other = other_agent.pid();
  int simulator = -1, coordinator = -1;
  ASSERT_TRUE(waitUntil(
      [&] {
        simulator = processRunning("igmpc-simulator", {mission.dir});
        coordinator = processRunning("igmpc-coordinator", {mission.dir});
        return simulator > 0 && coordinator > 0;
      },
      std::chrono::seconds(30)));
  std::size_t shm_baseline = 0;
  long baseline[3] = {0, 0, 0};
  const auto start = std::chrono::steady_clock::now();
  for (int restart = 0; restart < kRestarts; ++restart) {
    const std::string log = mission.dir + "/agent-" + kVictimName + "-life.log";
    std::remove(log.c_str());  // not the last life's
    ChildProcess agent(command, log);
    // Alive: it joined and sent a step (the first life a few); then stopped (SIGTERM). Killed
    // lives are the restart test's: a life started at once after a SIGKILL over shared memory
    // was once not discovered for 30 s (docs/reliability.md).
    ASSERT_TRUE(waitUntil([&] { return lastPublishedStep(log) >= (restart == 0 ? 3 : 0); },
                          std::chrono::seconds(30)))
        << "restart " << restart << ":\n"
        << readText(log);
    if (restart == 0) ::kill(other, SIGSTOP);
    agent.signal(SIGTERM);
    // A stopped agent exits 3: its mission did not complete.
    EXPECT_EQ(agent.wait(std::chrono::seconds(20)), 3) << "restart " << restart;
    if (restart + 1 == kWarmUp) {
      shm_baseline = sharedMemoryFiles().size();
      baseline[0] = residentKib(simulator);
      baseline[1] = residentKib(coordinator);
      baseline[2] = residentKib(other);
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::size_t shm_after = sharedMemoryFiles().size();
  const long after[3] = {residentKib(simulator), residentKib(coordinator), residentKib(other)};
  const char* names[3] = {"simulator", "coordinator", "hung agent"};
  // The hung agent resumes and the mission completes without the restarted one.
  ::kill(other, SIGCONT);
  EXPECT_EQ(mission.launch.wait(std::chrono::seconds(120)), 0) << launchLog(mission.dir);
  EXPECT_EQ(other_agent.wait(std::chrono::seconds(30)), 0);
  const nlohmann::json coordinator_report = mission.json("coordinator.json");
  EXPECT_TRUE(coordinator_report.at("completed").get<bool>());
  EXPECT_EQ(coordinator_report.at("gaps").get<int>(), 0);
  EXPECT_LE(shm_after, shm_baseline) << "Fast DDS shared-memory files grew";
  std::cout << "[ measured ] " << kRestarts << " restarts in " << seconds << " s ("
            << seconds / kRestarts << " s each); /dev/shm files " << shm_baseline << " -> "
            << shm_after << "; duplicates refused " << coordinator_report.at("duplicates");
  for (int i = 0; i < 3; ++i) {
    std::cout << "; " << names[i] << " " << baseline[i] << " -> " << after[i] << " KiB";
    // Flat: less than 16 KiB per restart after the baseline (allocator noise aside). Not under
    // AddressSanitizer, whose allocator grows a process by megabytes over the soak even with
    // its quarantine off (docs/reliability.md); there LeakSanitizer checks each process at exit.
    if (!IGMPC_HAS_ADDRESS_SANITIZER) {
      EXPECT_LT(after[i] - baseline[i], 1024 + 16 * (kRestarts - kWarmUp)) << names[i];
    }
  }
  std::cout << "\n";
}

}  // namespace
}  // namespace igmpc::system_test
