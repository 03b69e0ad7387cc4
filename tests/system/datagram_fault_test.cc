// SPDX-License-Identifier: Apache-2.0
// Datagram faults the distributed runtime must survive (issue 7): every process's UDP transport
// delays, duplicates and reorders what it receives, on top of 30% packet loss in network
// namespaces, and the lockstep mission still computes every number of the fault-free run.
// docs/reliability.md states what it proves.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "system_test_support.h"

namespace igmpc::system_test {
namespace {

constexpr int kDelayMs = 20;
constexpr double kDuplicate = 0.2;
constexpr double kReorder = 0.2;
constexpr int kLossPercent = 30;

/// The --inject-* flags for every process launch-local.sh starts.
std::string injectFlags() {
  const std::vector<std::pair<std::string, std::string>> faults = {
      {"--inject-delay-ms", std::to_string(kDelayMs)},
      {"--inject-duplicate", std::to_string(kDuplicate)},
      {"--inject-reorder", std::to_string(kReorder)},
      {"--inject-seed", "11"}};
  std::string flags;
  for (const char* process : {"--simulator-arg", "--coordinator-arg", "--agent-arg"}) {
    for (const auto& [flag, value] : faults) {
      flags += std::string(" ") + process + " " + flag + " " + process + " " + value;
    }
  }
  return flags;
}

struct FaultCounts {
  long received = -1, delayed = -1, duplicated = -1, reordered = -1;
};

/// The counts of the "datagram faults: ..." line a process logs when it exits.
FaultCounts countsInLog(const std::string& path) {
  static const std::regex line(
      R"(datagram faults: (\d+) received, (\d+) delayed, (\d+) duplicated, (\d+) reordered)");
  const std::string text = readText(path);
  std::smatch match;
  FaultCounts counts;
  if (std::regex_search(text, match, line)) {
    counts = {std::stol(match[1]), std::stol(match[2]), std::stol(match[3]), std::stol(match[4])};
  }
  return counts;
}

/// The processes launch-local.sh started for a run in `dir`: simulator, coordinator, agent-<id>.
std::vector<std::string> processNames(const std::string& dir) {
  std::vector<std::string> names = {"simulator", "coordinator"};
  const std::string launch = readText(dir + "/launch.txt");
  const std::size_t at = launch.find("robots ");
  std::istringstream robots(launch.substr(at + 7, launch.find('\n', at) - at - 7));
  for (std::string robot; robots >> robot;) names.push_back("agent-" + robot);
  return names;
}

TEST(Faults, DelayedDuplicatedAndReorderedDatagramsChangeNoNumber) {
  const std::string in_process = freshRunDir("datagram-faults-in-process");
  const std::string distributed = freshRunDir("datagram-faults-distributed");
  ASSERT_EQ(runInProcess(scenario("geolocation_paper"), in_process, "--steps 12"), 0);
  const NamespacePair namespaces;
  ASSERT_TRUE(namespaces.error.empty()) << namespaces.error;
  for (const std::string& ns : {namespaces.core, namespaces.agents}) {
    const std::string error = NamespacePair::dropOutgoing(ns, kLossPercent);
    ASSERT_TRUE(error.empty()) << error;
  }
  ASSERT_EQ(launchLocal(scenario("geolocation_paper"), distributed, testDomain(),
                        "--steps 12 --network udp --core-netns " + namespaces.core +
                            " --agent-netns " + namespaces.agents + injectFlags()),
            0)
      << launchLog(distributed);
  expectSameRun(in_process, distributed);
  // The reliable protocol removed every second copy before the coordinator's ledger saw it.
  const nlohmann::json coordinator = readJson(distributed + "/coordinator.json");
  EXPECT_EQ(coordinator.at("duplicates"), 0);
  EXPECT_EQ(coordinator.at("gaps"), 0);

  // The faults were real: every process's transport counted them, and the rules their drops.
  std::cout << "[ measured ] datagrams (received, delayed, duplicated, reordered):";
  for (const std::string& process : processNames(distributed)) {
    const FaultCounts counts = countsInLog(distributed + "/" + process + ".log");
    EXPECT_GT(counts.received, 0) << process;
    EXPECT_GT(counts.delayed, 0) << process;
    EXPECT_GT(counts.duplicated, 0) << process;
    EXPECT_GT(counts.reordered, 0) << process;
    std::cout << " " << process << " " << counts.received << " " << counts.delayed << " "
              << counts.duplicated << " " << counts.reordered << ";";
  }
  for (const std::string& ns : {namespaces.core, namespaces.agents}) {
    EXPECT_GT(NamespacePair::droppedPackets(ns), 100) << ns;
  }
  std::cout << " packets dropped: core " << NamespacePair::droppedPackets(namespaces.core)
            << ", agents " << NamespacePair::droppedPackets(namespaces.agents) << "\n";
}

TEST(Faults, DatagramFaultFlagsWithSharedMemoryAreRefused) {
  const std::string log = output(binDir() + "/igmpc-agent " + scenario("geolocation_paper") +
                                 " --robot 0 --inject-delay-ms 20 2>&1; echo \"exit $?\"");
  EXPECT_NE(log.find("need --network udp"), std::string::npos) << log;
  EXPECT_NE(log.find("exit 2"), std::string::npos) << log;
  // One line of error, then the exit status.
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 2) << log;
}

}  // namespace
}  // namespace igmpc::system_test
