// SPDX-License-Identifier: Apache-2.0
// A fleet across hosts and networks without multicast (issue 22): every process on a network of
// its own, the networks joined by a router that does not route multicast, packets lost each way
// on every link, and discovery only through two Fast DDS discovery servers. The lockstep mission
// still computes every number of `igmpc run`, and a robot that joins after the first server died
// meets the fleet through the second. docs/runtime.md, "A fleet across hosts and networks (no
// multicast)", states what it proves and what it measured.
#include <gtest/gtest.h>

#include <signal.h>

#include <cctype>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "system_test_support.h"

// (A namespace of its own: the unity build puts this file beside the other fault tests.)
namespace igmpc::system_test::routed_fleet {
namespace {

constexpr int kLossPercent = 10;
constexpr int kSteps = 12;
constexpr int kServerPort = 11811;

// Where the processes run: one leaf (a host on a network of its own) each. The simulator and the
// coordinator on the first (with the second discovery server), the standby coordinator on the
// second, an agent on each of the third and fourth.
constexpr int kCoreLeaf = 0;
constexpr int kStandbyLeaf = 1;
constexpr int kAgentLeaves[] = {2, 3};  // robot 0, robot 1
constexpr int kLeaves = 4;

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// deploy/launch-local.sh for the paper mission on the leaves of `net` (UDP only), without its
/// output's redirection.
std::string fleetLaunch(const RoutedNamespaces& net, const std::string& dir, int timeout_seconds,
                        const std::string& flags) {
  std::string placement = " --core-netns " + net.leaves[kCoreLeaf] + " --standby --standby-netns " +
                          net.leaves[kStandbyLeaf];
  for (int robot = 0; robot < 2; ++robot) {
    placement +=
        " --agent-netns-of " + std::to_string(robot) + " " + net.leaves[kAgentLeaves[robot]];
  }
  return sourceDir() + "/deploy/launch-local.sh " + scenario("geolocation_paper") + " --bin " +
         binDir() + " --out " + dir + " --domain " + std::to_string(testDomain()) + " --steps " +
         std::to_string(kSteps) + " --network udp --timeout " + std::to_string(timeout_seconds) +
         placement + " " + flags;
}

/// The two discovery servers: server 0 on the router (the host in the middle), server 1 on the
/// simulator's leaf; both on port kServerPort.
struct DiscoveryServers {
  std::vector<std::string> addresses;
  std::vector<std::unique_ptr<ChildProcess>> processes;
  std::string error;

  /// ROS_DISCOVERY_SERVER as every client gets it: the servers in the order of their ids.
  std::string clientEnvironment() const {
    return "env ROS_DISCOVERY_SERVER='" + addresses[0] + ":" + std::to_string(kServerPort) + ";" +
           addresses[1] + ":" + std::to_string(kServerPort) + "' ";
  }
};

DiscoveryServers startServers(const RoutedNamespaces& net, const std::string& dir) {
  DiscoveryServers servers;
  const std::string namespaces[] = {net.router, net.leaves[kCoreLeaf]};
  servers.addresses = {net.routerAddress(kCoreLeaf), net.leafAddress(kCoreLeaf)};
  for (int id = 0; id < 2; ++id) {
    const std::string log = dir + "/server-" + std::to_string(id) + ".log";
    servers.processes.push_back(std::make_unique<ChildProcess>(
        "ip netns exec " + namespaces[id] + " fast-discovery-server -i " + std::to_string(id) +
            " -l " + servers.addresses[id] + " -p " + std::to_string(kServerPort),
        log));
    if (!waitUntil([&] { return readText(log).find("Server is running") != std::string::npos; },
                   std::chrono::seconds(10))) {
      servers.error = "discovery server " + std::to_string(id) + " did not start: " + readText(log);
    }
  }
  // As in a deployment, the servers run before the robots start. Started the moment both
  // servers said they run (10% loss), the simulator often did not hear server 0 until its
  // start-up rejoin at 15 s (8 of 10 runs), and with server 0 then killed it matched a robot that
  // joined later only after that rejoin. A second later, every client heard both servers within
  // 1.1 s (14 of 14 runs). docs/runtime.md, "A fleet across hosts and networks (no multicast)".
  std::this_thread::sleep_for(std::chrono::seconds(1));
  return servers;
}

/// The simulator's wall time over the steps of the run in `dir` [s] (start-up and end aside).
double stepSeconds(const std::string& dir) {
  const nlohmann::json simulator = readJson(dir + "/simulator.json");
  double seconds = 0.0;
  for (const nlohmann::json& step : simulator.at("step_wall_seconds"))
    seconds += step.get<double>();
  return seconds;
}

/// How often `text` holds `word`.
int countOf(const std::string& text, const std::string& word) {
  int count = 0;
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    ++count;
  }
  return count;
}

std::string trimmed(std::string text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
  return text;
}

TEST(RoutedFleet, MeetsOnlyThroughTheDiscoveryServersAndFliesTheInProcessRunThroughLoss) {
  const std::string in_process = freshRunDir("routed-fleet-in-process");
  const std::string multicast_only = freshRunDir("routed-fleet-multicast-only");
  const std::string served = freshRunDir("routed-fleet-served");
  ASSERT_EQ(
      runInProcess(scenario("geolocation_paper"), in_process, "--steps " + std::to_string(kSteps)),
      0);
  const RoutedNamespaces net(kLeaves);
  ASSERT_TRUE(net.error.empty()) << net.error;

  // Fast DDS's default discovery (multicast), no loss, no server: the router carries unicast
  // only, so no process meets another and launch-local stops them at its timeout.
  EXPECT_EQ(run("env -u ROS_DISCOVERY_SERVER " + fleetLaunch(net, multicast_only, 20, "") + " >>" +
                multicast_only + "/launch.log 2>&1"),
            124)
      << launchLog(multicast_only);
  EXPECT_EQ(readJson(multicast_only + "/simulator.json")["steps_done"].get<int>(), 0)
      << launchLog(multicast_only);
  EXPECT_FALSE(std::filesystem::exists(multicast_only + "/run.json"));

  const DiscoveryServers servers = startServers(net, served);
  ASSERT_TRUE(servers.error.empty()) << servers.error;
  const std::string error = net.dropOnLinks(kLossPercent);
  ASSERT_TRUE(error.empty()) << error;
  const auto start = std::chrono::steady_clock::now();
  const int status = run(servers.clientEnvironment() + fleetLaunch(net, served, 150, "") + " >>" +
                         served + "/launch.log 2>&1");
  const double seconds = secondsSince(start);
  ASSERT_EQ(status, 0) << launchLog(served);
  expectSameRun(in_process, served);
  expectSameRun(in_process, served + "/standby");  // the standby, on its own network, too
  const nlohmann::json coordinator = readJson(served + "/coordinator.json");
  EXPECT_EQ(coordinator.at("duplicates"), 0);
  EXPECT_EQ(coordinator.at("gaps"), 0);

  // The loss was real on every link, each way (about 10% of some hundreds of packets).
  std::cout << "[ measured ] served run through " << kLossPercent << "% loss: launch " << seconds
            << " s, its " << kSteps << " steps " << stepSeconds(served)
            << " s; packets dropped (from leaf, to leaf):";
  for (int leaf = 0; leaf < kLeaves; ++leaf) {
    EXPECT_GT(net.droppedFromLeaf(leaf), 10) << net.leaves[leaf];
    EXPECT_GT(net.droppedToLeaf(leaf), 10) << net.leaves[leaf];
    std::cout << " leaf " << leaf << " " << net.droppedFromLeaf(leaf) << " "
              << net.droppedToLeaf(leaf) << ";";
  }
  std::cout << "\n";
}

TEST(RoutedFleet, RobotJoiningAfterTheFirstServerDiedMeetsTheFleetThroughTheSecond) {
  const std::string in_process = freshRunDir("routed-fleet-late-in-process");
  const std::string dir = freshRunDir("routed-fleet-late");
  ASSERT_EQ(
      runInProcess(scenario("geolocation_paper"), in_process, "--steps " + std::to_string(kSteps)),
      0);
  const RoutedNamespaces net(kLeaves);
  ASSERT_TRUE(net.error.empty()) << net.error;
  const DiscoveryServers servers = startServers(net, dir);
  ASSERT_TRUE(servers.error.empty()) << servers.error;
  const std::string error = net.dropOnLinks(kLossPercent);
  ASSERT_TRUE(error.empty()) << error;

  // Robot 1 runs apart (--external): the others start, meet through the servers and wait for
  // it. Their debug logs name every participant they discover: each has heard both servers and
  // the other two before the first server is killed.
  const auto start = std::chrono::steady_clock::now();
  ChildProcess launch(servers.clientEnvironment() +
                          fleetLaunch(net, dir, 150, "--external agent-1 --log-level debug"),
                      dir + "/launch.log");
  const std::vector<std::pair<std::string, std::vector<std::string>>> meetings = {
      {"simulator", {"igmpc-coordinator", "igmpc-agent-0"}},
      {"coordinator", {"igmpc-simulator", "igmpc-agent-0"}},
      {"agent-0", {"igmpc-simulator", "igmpc-coordinator"}}};
  const auto metEveryone = [&] {
    for (const auto& [process, peers] : meetings) {
      const std::string log = readText(dir + "/" + process + ".log");
      std::vector<std::string> names = peers;
      names.push_back("eProsima Default Server number 0");
      names.push_back("eProsima Default Server number 1");
      for (const std::string& name : names) {
        if (log.find("discovered participant '" + name + "'") == std::string::npos) return false;
      }
    }
    return true;
  };
  ASSERT_TRUE(waitUntil(metEveryone, std::chrono::seconds(60))) << readText(dir + "/simulator.log");
  const double met_seconds = secondsSince(start);

  // The first server's host fails; then robot 1 starts, on its own leaf, and can only meet the
  // others through the second server (multicast does not cross the router, as the test above
  // shows).
  servers.processes[0]->signal(SIGKILL);
  ASSERT_EQ(servers.processes[0]->wait(std::chrono::seconds(10)), 128 + SIGKILL);
  const std::string command = trimmed(readText(dir + "/agent-1.command"));
  ASSERT_NE(command.find(net.leaves[kAgentLeaves[1]]), std::string::npos) << command;
  const auto joined = std::chrono::steady_clock::now();
  ChildProcess agent(servers.clientEnvironment() + command, dir + "/agent-1.log");
  ASSERT_EQ(launch.wait(std::chrono::seconds(150)), 0) << launchLog(dir);
  EXPECT_EQ(agent.wait(std::chrono::seconds(30)), 0) << readText(dir + "/agent-1.log");
  const double joined_seconds = secondsSince(joined);
  expectSameRun(in_process, dir);
  EXPECT_NE(readText(dir + "/agent-1.log").find("discovered participant 'igmpc-coordinator'"),
            std::string::npos);
  EXPECT_EQ(readText(dir + "/agent-1.log").find("'eProsima Default Server number 0'"),
            std::string::npos);
  // Through the second server alone the late robot was met without any process falling back on
  // its start-up rejoin (after 15 s of not hearing a peer it needs).
  for (const std::string process : {"simulator", "coordinator", "standby", "agent-0", "agent-1"}) {
    EXPECT_EQ(countOf(readText(dir + "/" + process + ".log"), "rejoining"), 0) << process;
  }
  std::cout << "[ measured ] three processes met in " << met_seconds << " s; the mission ended "
            << joined_seconds << " s after robot 1 started with server 0 dead (its " << kSteps
            << " steps " << stepSeconds(dir)
            << " s); packets dropped on robot 1's link: " << net.droppedFromLeaf(kAgentLeaves[1])
            << " from it, " << net.droppedToLeaf(kAgentLeaves[1]) << " to it\n";
}

}  // namespace
}  // namespace igmpc::system_test::routed_fleet
