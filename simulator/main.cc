// SPDX-License-Identifier: Apache-2.0
// igmpc-simulator: the ground truth of a distributed mission (docs/runtime.md).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <string>

#include "igmpc/dds/fastdds_transport.h"
#include "igmpc/logging.h"
#include "igmpc/runtime_cli/runtime_flags.h"
#include "simulator/geolocation_simulator_node.h"
#include "simulator/splam_simulator_node.h"

int main(int argc, char** argv) {
  using namespace igmpc;
  CLI::App app{
      "igmpc-simulator: owns the ground truth of a distributed mission, publishes the step clock, "
      "each robot's pose and its observations, and moves the robots with the agents' commands."};
  runtime::RuntimeFlags flags;
  runtime::addRuntimeFlags(app, flags, "igmpc-simulator");
  runtime::SimulatorNodeOptions options;
  app.add_option("--startup-timeout", options.startup_timeout_seconds,
                 "Wait at most this long for every agent (and the coordinator) before step 0 [s]")
      ->capture_default_str();
  app.add_option("--start-delay", options.start_delay_seconds,
                 "Wait at least this long before step 0 [s], so processes outside the mission "
                 "can discover it first")
      ->capture_default_str();
  app.add_flag("--wait-for-viewer", options.wait_for_viewer,
               "Geolocation: before step 0 also wait (--startup-timeout at most) until a viewer "
               "started with --announce hears every process of the mission, so it sees every "
               "step");
  app.add_flag("--expect-standby", options.expect_standby,
               "Geolocation: before step 0 also wait for the standby coordinator "
               "(igmpc-coordinator --standby), so it plans from the first step");
  app.add_option("--min-step-seconds", options.min_step_seconds,
                 "Lockstep: every step lasts at least this long [s] (0: as long as the commands "
                 "take); the fault tests pace missions with it")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  bool no_coordinator = false;
  app.add_flag("--no-coordinator", no_coordinator,
               "Do not wait for a coordinator (geolocation agents then fly on their fallback)");
  app.add_option("--command-timeout", options.command_timeout_seconds,
                 "Lockstep: advance without the commands still missing after this long [s]")
      ->capture_default_str();
  app.add_option("--liveliness-timeout", options.liveliness_timeout_seconds,
                 "A process silent for this long is not live [s]")
      ->capture_default_str();
  bool list_robots = false;
  app.add_flag("--list-robots", list_robots,
               "Print the mission kind and its robot ids (\"geolocation 0 1\") and exit: what "
               "deploy/launch-local.sh starts agents for");
  if (const std::optional<int> code = runtime::parseCommandLine(app, argc, argv)) return *code;
  options.expect_coordinator = !no_coordinator;

  return runtime::runProcess(flags, [&] {
    const Scenario scenario = runtime::loadRuntimeScenario(flags);
    if (list_robots) {
      std::string line = missionKind(scenario);
      if (const auto* geolocation = std::get_if<GeolocationMissionConfig>(&scenario.mission)) {
        for (const GeolocationUavConfig& uav : geolocation->uavs) {
          line += " " + std::to_string(uav.id.value);
        }
      } else {
        line += " " + std::to_string(std::get<SplamMissionConfig>(scenario.mission).robot.value);
      }
      std::printf("%s\n", line.c_str());
      return 0;
    }
    options.mode = runtime::stepMode(flags);
    options.rejoin_after_seconds = flags.rejoin_after_seconds;
    const dds::FastDdsOptions transport_options = runtime::fastDdsOptions(flags, "igmpc-simulator");
    options.mission_tag = transport_options.mission;
    // Step by step, so that the process restarted with the same --out goes on from it.
    options.journal_path = runtime::journalPath(flags, "simulator");
    dds::FastDdsTransport transport(transport_options);
    const std::filesystem::path out(flags.out);
    bool completed = false;
    if (const auto* geolocation = std::get_if<GeolocationMissionConfig>(&scenario.mission)) {
      runtime::GeolocationSimulatorNode node(*geolocation, transport, options);
      const runtime::SimulatorReport report = node.run();
      if (!flags.out.empty()) runtime::writeSimulatorReport(report, out / "simulator.json");
      completed = report.completed;
    } else {
      runtime::SplamSimulatorNode node(std::get<SplamMissionConfig>(scenario.mission), transport,
                                       options);
      const runtime::SimulatorReport report = node.run();
      if (!flags.out.empty()) runtime::writeSimulatorReport(report, out / "simulator.json");
      completed = report.completed;
    }
    return completed ? 0 : 3;
  });
}
