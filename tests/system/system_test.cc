// SPDX-License-Identifier: Apache-2.0
// System tests: real processes over real Fast DDS, started by deploy/launch-local.sh.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "igmpc/scenario/scenario.h"
#include "system_test_support.h"

extern char** environ;

namespace igmpc::system_test {
namespace {

using nlohmann::json;

TEST(DistributedLockstep, GeolocationRunEqualsInProcessRun) {
  // 20 steps: the UAVs see targets from step 9 on, so contributions are fused.
  const std::string in_process = freshRunDir("geolocation-in-process");
  const std::string distributed = freshRunDir("geolocation-distributed");
  ASSERT_EQ(runInProcess(scenario("geolocation_paper"), in_process, "--steps 20"), 0);
  ASSERT_EQ(launchLocal(scenario("geolocation_paper"), distributed, testDomain(), "--steps 20"), 0)
      << launchLog(distributed);
  expectSameRun(in_process, distributed);
  // Every launch ends with the run's report beside its record.
  EXPECT_TRUE(std::filesystem::exists(distributed + "/report.html")) << launchLog(distributed);
  EXPECT_TRUE(std::filesystem::exists(distributed + "/paths.svg"));
  const json coordinator = readJson(distributed + "/coordinator.json");
  EXPECT_GT(coordinator["contributions_fused"].get<int>(), 0);
  EXPECT_EQ(coordinator["incomplete_fusions"].get<int>(), 0);
  EXPECT_EQ(coordinator["invalid_samples"].get<int>(), 0);
  EXPECT_EQ(readJson(distributed + "/simulator.json")["missing_commands"].get<int>(), 0);
}

TEST(DistributedLockstep, IpoptRefinedGeolocationRunEqualsInProcessRun) {
  // The product's planner: EETS seeding Ipopt in the coordinator.
  const std::string in_process = freshRunDir("refined-in-process");
  const std::string distributed = freshRunDir("refined-distributed");
  const std::string flags = "--steps 20 --refine ipopt";
  ASSERT_EQ(runInProcess(scenario("geolocation_paper"), in_process, flags), 0);
  ASSERT_EQ(launchLocal(scenario("geolocation_paper"), distributed, testDomain(), flags), 0)
      << launchLog(distributed);
  expectSameRun(in_process, distributed);
  const json record = readJson(distributed + "/run.json");
  // Every step with a feasible EETS plan is refined (an infeasible step flies the fallback).
  EXPECT_EQ(record["refinements_tried"].get<int>(), 20 - record["infeasible_steps"].get<int>());
  EXPECT_GT(record["refinements_accepted"].get<int>(), 0);
}

TEST(DistributedLockstep, SplamRunEqualsInProcessRun) {
  const std::string in_process = freshRunDir("splam-in-process");
  const std::string distributed = freshRunDir("splam-distributed");
  ASSERT_EQ(runInProcess(scenario("splam_paper"), in_process, "--steps 40"), 0);
  ASSERT_EQ(launchLocal(scenario("splam_paper"), distributed, testDomain(), "--steps 40"), 0)
      << launchLog(distributed);
  expectSameRun(in_process, distributed);
  EXPECT_FALSE(std::filesystem::exists(distributed + "/coordinator.log"))
      << "SPLAM runs without a coordinator";
}

TEST(DistributedLockstep, SplamRunEqualsInProcessRunForEveryStrategyAStepWithoutAPlanAndNoise) {
  // Issue 17: the SPLAM agent had its own copy of the mission loop, which with no plan drove on
  // with the first option (igmpc run turns in place) and recorded the planner's horizon for
  // fixed and random (igmpc run: 0); the simulator process ignored simulated_noise_scale. One
  // step object (SplamRobotStep) now runs both. 300 steps with the noise doubled: in the
  // Release build every strategy has steps without a plan (4 to 16 of them); which do depends
  // on the compiler's arithmetic, so the test asks for some over the four strategies.
  std::string text = readText(scenario("splam_paper"));
  const std::string seed_line = "  seed: 1\n";
  ASSERT_NE(text.find(seed_line), std::string::npos);
  text.replace(text.find(seed_line), seed_line.size(), seed_line + "  simulated_noise_scale: 2\n");
  const std::string noisy = freshRunDir("splam-noisy") + "/splam_noisy.textproto";
  std::ofstream(noisy) << text;
  int steps_without_a_plan = 0;
  for (const std::string strategy : {"mpc", "greedy", "fixed", "random"}) {
    const std::string in_process = freshRunDir("splam-" + strategy + "-in-process");
    const std::string distributed = freshRunDir("splam-" + strategy + "-distributed");
    const std::string flags = "--steps 300 --strategy " + strategy;
    ASSERT_EQ(runInProcess(noisy, in_process, flags), 0) << strategy;
    ASSERT_EQ(launchLocal(noisy, distributed, testDomain(), flags), 0)
        << strategy << launchLog(distributed);
    expectSameRun(in_process, distributed);
    const json record = readJson(distributed + "/run.json");
    steps_without_a_plan += record.at("infeasible_steps").get<int>();
    if (strategy == "fixed" || strategy == "random") {
      EXPECT_EQ(record.at("horizon").get<int>(), 0) << strategy;
    }
  }
  EXPECT_GT(steps_without_a_plan, 0) << "no step without a plan in any strategy's run";
}

TEST(DistributedRealTime, MissionCompletesWithLateStepCounters) {
  const std::string dir = freshRunDir("realtime");
  ASSERT_EQ(launchLocal(scenario("geolocation_paper"), dir, testDomain(),
                        "--mode realtime --steps 4 --strategy greedy"),
            0)
      << launchLog(dir);
  const json simulator = readJson(dir + "/simulator.json");
  EXPECT_EQ(simulator["steps_done"].get<int>(), 4);
  EXPECT_TRUE(simulator.contains("late_steps"));
  EXPECT_TRUE(readJson(dir + "/coordinator.json").contains("late_plans"));
  EXPECT_EQ(readJson(dir + "/run.json")["steps"].get<int>(), 4);
  // The terminal (launch.log) showed the coordinator's line of every step as it came.
  const std::string terminal = launchLog(dir);
  for (int step = 1; step <= 4; ++step) {
    EXPECT_NE(terminal.find("coordinator: step " + std::to_string(step) + " of 4: "),
              std::string::npos)
        << step << "\n"
        << terminal;
  }
  EXPECT_NE(terminal.find("fallback (off-plan) steps"), std::string::npos) << terminal;
}

TEST(FaultInjection, BadContributionsAreCountedAndNotFused) {
  const std::string in_process = freshRunDir("faults-in-process");
  const std::string distributed = freshRunDir("faults-distributed");
  const int domain = testDomain();
  ASSERT_EQ(runInProcess(scenario("geolocation_paper"), in_process, ""), 0);
  // The injector publishes first and stays until the coordinator's reader has come and gone:
  // the topic is transient local, so the coordinator receives the samples when it matches the
  // injector. Validation checks ids and numbers before steps, so each sample's reason does not
  // depend on when it arrives.
  std::thread injector([&] {
    EXPECT_EQ(run(binDir() + "/igmpc-fault-injector --domain " + std::to_string(domain) +
                  " --qos " + sourceDir() + "/deploy/fastdds_profiles.xml --step 50 --scenario " +
                  scenario("geolocation_paper") + " --run-id bad-contributions >" + distributed +
                  "/injector.log 2>&1"),
              0);
  });
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (readText(distributed + "/injector.log").find("published") == std::string::npos &&
         std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  // The mission lasts well under a second; the simulator's start delay gives the coordinator
  // time to discover the injector first.
  const int status =
      launchLocal(scenario("geolocation_paper"), distributed, domain,
                  "--run-id bad-contributions --simulator-arg --start-delay --simulator-arg 3");
  injector.join();
  ASSERT_EQ(status, 0) << launchLog(distributed);
  const json drops = readJson(distributed + "/coordinator.json")["drops"];
  ASSERT_TRUE(drops.contains("contribution")) << drops.dump();
  EXPECT_EQ(drops["contribution"].value("non_finite", 0), 1);
  EXPECT_EQ(drops["contribution"].value("unknown_id", 0), 1);
  EXPECT_EQ(drops["contribution"].value("wrong_size", 0), 1);
  EXPECT_EQ(drops["contribution"].value("stale_step", 0), 1);
  // Not fused: the run is the in-process run.
  expectSameRun(in_process, distributed);
  EXPECT_NE(readText(distributed + "/coordinator.log").find("dropped a contribution"),
            std::string::npos);
}

/// Samples counted as another mission's, over every topic, in a process report's "drops".
long foreignSamples(const json& drops) {
  long total = 0;
  for (const auto& [topic, reasons] : drops.items()) total += reasons.value("foreign_mission", 0);
  return total;
}

TEST(MissionsOnOneDomain, TwoLaunchesStartedTogetherDoNotMix) {
  // Issue 23: two launches on one domain (UDP, where they mixed before every sample carried
  // its mission's tag), the second with another seed. Each must be its own in-process run, and
  // each coordinator must have seen (and dropped) the other mission's samples: they overlapped.
  const std::string scenario_file = scenario("geolocation_paper");
  const std::string first_in_process = freshRunDir("two-missions-first-in-process");
  const std::string second_in_process = freshRunDir("two-missions-second-in-process");
  const std::string first = freshRunDir("two-missions-first");
  const std::string second = freshRunDir("two-missions-second");
  ASSERT_EQ(runInProcess(scenario_file, first_in_process, "--steps 30"), 0);
  ASSERT_EQ(runInProcess(scenario_file, second_in_process, "--steps 30 --seed 7"), 0);
  const int domain = testDomain();
  // Both wait 2 s before step 0, so their missions run side by side.
  const std::string flags =
      "--network udp --steps 30 --simulator-arg --start-delay "
      "--simulator-arg 2";
  int second_status = -1;
  std::thread other(
      [&] { second_status = launchLocal(scenario_file, second, domain, flags + " --seed 7"); });
  const int first_status = launchLocal(scenario_file, first, domain, flags);
  other.join();
  ASSERT_EQ(first_status, 0) << launchLog(first);
  ASSERT_EQ(second_status, 0) << launchLog(second);
  expectSameRun(first_in_process, first);
  expectSameRun(second_in_process, second);
  for (const std::string& dir : {first, second}) {
    const json coordinator = readJson(dir + "/coordinator.json");
    EXPECT_GT(foreignSamples(coordinator.at("drops")), 0) << dir << coordinator.at("drops").dump();
    EXPECT_EQ(coordinator.at("invalid_samples").get<int>(), 0) << dir;
    EXPECT_EQ(coordinator.at("duplicates").get<int>(), 0) << dir;
    EXPECT_NE(readText(dir + "/coordinator.log").find("another mission shares this DDS domain"),
              std::string::npos)
        << dir;
  }
  // launch-local.sh said the domain was taken, by whichever launch came second.
  EXPECT_NE((readText(first + "/launch.log") + readText(second + "/launch.log"))
                .find("is in use by another launch"),
            std::string::npos);
}

TEST(Fallback, AgentsWithoutCoordinatorKeepFlyingWithinConstraints) {
  const std::string dir = freshRunDir("fallback");
  const int steps = 10;
  ASSERT_EQ(launchLocal(scenario("geolocation_paper"), dir, testDomain(),
                        "--no-coordinator --steps " + std::to_string(steps) +
                            " --agent-arg --startup-grace --agent-arg 1"
                            " --agent-arg --absent-coordinator-timeout --agent-arg 0.2"),
            0)
      << launchLog(dir);
  const Scenario loaded = loadScenario(scenario("geolocation_paper"));
  const auto& config = std::get<GeolocationMissionConfig>(loaded.mission);
  for (const GeolocationUavConfig& uav : config.uavs) {
    const std::string name = "agent-" + std::to_string(uav.id.value);
    const json agent = readJson(dir + "/" + name + ".json");
    EXPECT_TRUE(agent["completed"].get<bool>()) << name;
    EXPECT_EQ(agent["fallback_steps"].get<int>(), steps) << name;
    EXPECT_EQ(agent["infeasible_fallbacks"].get<int>(), 0) << name;
    for (const json& step : agent["steps"]) {
      if (step["step"].get<int>() == steps) continue;  // The last step has no command.
      EXPECT_TRUE(step["fallback"].get<bool>() && step["feasible"].get<bool>()) << step.dump();
    }
    EXPECT_NE(readText(dir + "/" + name + ".log").find("fallback greedy roll"), std::string::npos);
  }
  const json simulator = readJson(dir + "/simulator.json");
  EXPECT_EQ(simulator["steps_done"].get<int>(), steps);
  EXPECT_EQ(simulator["missing_commands"].get<int>(), 0);
  for (const json& step : simulator["poses"]) {
    for (const json& pose : step) {
      EXPECT_TRUE(config.area.contains({pose[0].get<double>(), pose[1].get<double>()}));
    }
  }
}

TEST(LaunchLocal, InterruptLeavesNoProcessAndNoSharedMemoryFile) {
  const std::string dir = freshRunDir("interrupt");
  const std::set<std::string> before = sharedMemoryFiles();
  const std::string script = sourceDir() + "/deploy/launch-local.sh";
  const std::string scenario_file = scenario("geolocation_paper");
  const std::string bin = binDir();
  const std::string domain = std::to_string(testDomain());
  // Real time, 1 s steps, 100 steps: surely still running when interrupted.
  std::vector<std::string> arguments{script,    scenario_file, "--bin",  bin,      "--out",
                                     dir,       "--domain",    domain,   "--mode", "realtime",
                                     "--steps", "100",         "--quiet"};
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  pid_t launcher = 0;
  ASSERT_EQ(posix_spawn(&launcher, script.c_str(), nullptr, nullptr, argv.data(), environ), 0);

  // Wait until the mission runs (the simulator logs its start), then Ctrl-C the launcher.
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (readText(dir + "/simulator.log").find("realtime mode") == std::string::npos &&
         std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  std::this_thread::sleep_for(std::chrono::seconds(2));
  ASSERT_FALSE(processesMentioning(dir).empty()) << "the mission should be running";
  ASSERT_EQ(kill(launcher, SIGINT), 0);
  int status = 0;
  ASSERT_EQ(waitpid(launcher, &status, 0), launcher);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);

  EXPECT_TRUE(processesMentioning(dir).empty()) << "a process of the run survived";
  std::vector<std::string> left;
  for (const std::string& name : sharedMemoryFiles()) {
    if (!before.contains(name)) left.push_back(name);
  }
  EXPECT_TRUE(left.empty()) << left.size() << " new /dev/shm files, first " << left.front();
  // Every process saw the stop and said so, rather than being killed.
  EXPECT_NE(readText(dir + "/simulator.log").find("simulator:"), std::string::npos);
}

// A Fast DDS discovery server (docs/runtime.md, "Through a discovery server"): with
// ROS_DISCOVERY_SERVER every process is a client of the server and discovers only through it.
// Without the server the processes never meet; with it the mission equals the in-process run.
TEST(DiscoveryServer, ProcessesMeetThroughTheServerAndOnlyThroughIt) {
  const std::string in_process = freshRunDir("discovery-server-in-process");
  const std::string alone = freshRunDir("discovery-server-absent");
  const std::string served = freshRunDir("discovery-server-distributed");
  ASSERT_EQ(runInProcess(scenario("geolocation_paper"), in_process, "--steps 6"), 0);
  const std::string port = std::to_string(11811 + testDomain());
  const std::string client = "ROS_DISCOVERY_SERVER=127.0.0.1:" + port + " ";
  const std::string launch = sourceDir() + "/deploy/launch-local.sh " +
                             scenario("geolocation_paper") + " --bin " + binDir() +
                             " --steps 6 --domain " + std::to_string(testDomain());
  // No server: launch-local stops the processes at its timeout (exit 124).
  EXPECT_EQ(
      run(client + launch + " --timeout 20 --out " + alone + " >" + alone + "/launch.log 2>&1"),
      124)
      << launchLog(alone);
  EXPECT_EQ(readJson(alone + "/simulator.json")["steps_done"].get<int>(), 0) << launchLog(alone);
  // ... and no record of zero steps stands for the mission that was never flown.
  EXPECT_FALSE(std::filesystem::exists(alone + "/run.json"));

  const std::string pid_file = served + "/server.pid";
  ASSERT_EQ(run("fast-discovery-server -i 0 -l 127.0.0.1 -p " + port + " >" + served +
                "/server.log 2>&1 & echo $! >" + pid_file),
            0);
  const int status =
      run(client + launch + " --timeout 150 --out " + served + " >>" + served + "/launch.log 2>&1");
  const std::string server_pid = readText(pid_file);
  run("kill " + server_pid + " 2>/dev/null");
  ASSERT_EQ(status, 0) << launchLog(served) << readText(served + "/server.log");
  expectSameRun(in_process, served);
}

TEST(NetworkNamespaces, AgentsInTheirOwnNamespaceTalkOverTheVeth) {
  const std::string in_process = freshRunDir("netns-in-process");
  const std::string distributed = freshRunDir("netns-distributed");
  ASSERT_EQ(runInProcess(scenario("geolocation_paper"), in_process, "--steps 12"), 0);
  long received = 0, sent = 0;
  {
    const NamespacePair namespaces;
    ASSERT_TRUE(namespaces.error.empty()) << namespaces.error;
    const long received_before = namespaces.agentLinkBytes("rx");
    const long sent_before = namespaces.agentLinkBytes("tx");
    ASSERT_GE(received_before, 0);
    ASSERT_EQ(launchLocal(scenario("geolocation_paper"), distributed, testDomain(),
                          "--steps 12 --network udp --core-netns " + namespaces.core +
                              " --agent-netns " + namespaces.agents),
              0)
        << launchLog(distributed);
    received = namespaces.agentLinkBytes("rx") - received_before;
    sent = namespaces.agentLinkBytes("tx") - sent_before;
  }
  // Poses, observations, estimates and plans in; contributions, commands, heartbeats out.
  EXPECT_GT(received, 20000);
  EXPECT_GT(sent, 20000);
  expectSameRun(in_process, distributed);
  EXPECT_TRUE(output("ip netns list").find("igmpc-core-" + std::to_string(::getpid())) ==
              std::string::npos);
}

TEST(DockerCompose, ConfigValidatesWithOneServicePerProcess) {
  const std::string compose = sourceDir() + "/deploy/docker-compose.yml";
  EXPECT_EQ(run("docker-compose -f " + compose + " config -q"), 0);
  const std::string services = output("docker-compose -f " + compose + " config --services");
  for (const char* service : {"discovery-server-0", "discovery-server-1", "simulator",
                              "coordinator", "standby", "agent-0", "agent-1"}) {
    EXPECT_NE(services.find(service), std::string::npos) << service << " in\n" << services;
  }
  // Every mission process is a client of both discovery servers, in the order of their ids.
  const std::string config = output("docker-compose -f " + compose + " config");
  const std::string client =
      "ROS_DISCOVERY_SERVER: discovery-server-0:11811;discovery-server-1:11811";
  int clients = 0;
  for (std::size_t at = config.find(client); at != std::string::npos;
       at = config.find(client, at + 1)) {
    ++clients;
  }
  EXPECT_EQ(clients, 5) << config;
}

/// deploy/scale-test.sh with `uavs` UAVs and `targets` targets for `steps` steps (its default
/// options: greedy, 3 options each) in run folder `name`; checks that it completed with every
/// agent on the coordinator's plans.
struct ScaleRun {
  std::string dir;
  std::string report;  ///< The script's summary.
};
ScaleRun runScaleTest(const std::string& name, int uavs, int targets, int steps) {
  const std::string dir = freshRunDir(name);
  const std::string command = sourceDir() + "/deploy/scale-test.sh --uavs " + std::to_string(uavs) +
                              " --targets " + std::to_string(targets) + " --steps " +
                              std::to_string(steps) + " --out " + dir + " --timeout 200 --bin " +
                              binDir() + " --domain " + std::to_string(testDomain());
  const std::string report = output(command + " 2>" + dir + "/scale.log");
  const std::string status = "uavs " + std::to_string(uavs) + " targets " +
                             std::to_string(targets) + " steps " + std::to_string(steps) +
                             " status 0";
  EXPECT_NE(report.find(status), std::string::npos) << report << readText(dir + "/scale.log");
  EXPECT_EQ(readJson(dir + "/coordinator.json")["steps_fused"].get<int>(), steps);
  for (int robot = 0; robot < uavs; ++robot) {
    const json agent = readJson(dir + "/agent-" + std::to_string(robot) + ".json");
    EXPECT_TRUE(agent["completed"].get<bool>()) << robot;
    EXPECT_EQ(agent["fallback_steps"].get<int>(), 0) << robot;
  }
  return {dir, report};
}

TEST(ScaleTest, EightUavsAndTwentyTargetsInLockstep) {
  const auto [dir, report] = runScaleTest("scale-8x20", 8, 20, 5);
  const json coordinator = readJson(dir + "/coordinator.json");
  EXPECT_EQ(coordinator["incomplete_fusions"].get<int>(), 0);
  // The summary reports step percentiles and every process's peak memory.
  EXPECT_NE(report.find(" p99 "), std::string::npos) << report;
  EXPECT_NE(report.find("peak memory      simulator "), std::string::npos) << report;
  EXPECT_GT(coordinator["peak_rss_kib"].get<long>(), 1024) << "at least 1 MiB resident";
  // And every process's CPU time per step: the coordinator fused and planned, so it used some.
  EXPECT_NE(report.find("cpu per step     simulator "), std::string::npos) << report;
  EXPECT_GT(coordinator["cpu_seconds"]["user"].get<double>() +
                coordinator["cpu_seconds"]["system"].get<double>(),
            0.0);
  EXPECT_EQ(report.find("nan ms"), std::string::npos) << report;
}

TEST(ScaleTest, SixteenUavsAndAHundredTargetsPlanEveryStepWithTheDefaultOptions) {
  // Issue 23: with the default options this team never planned (the exact joint search of
  // greedy has 3^16 = 43 million children per node: 18-83 s and 11 GiB a step, every agent
  // waiting out its plan timeout). The default team search ("auto") plans it by coordinate
  // descent: every step has the coordinator's plan, in a small fraction of that memory.
  const auto [dir, report] = runScaleTest("scale-16x100", 16, 100, 3);
  const json coordinator = readJson(dir + "/coordinator.json");
  EXPECT_LT(coordinator["peak_rss_kib"].get<long>(), 1024L * 1024L) << "under 1 GiB resident";
  std::cout << "[ measured ] " << report;
}

}  // namespace
}  // namespace igmpc::system_test
