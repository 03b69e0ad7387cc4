// SPDX-License-Identifier: Apache-2.0
// igmpc-agent: one robot of a distributed mission (docs/runtime.md).
#include <CLI/CLI.hpp>
#include <filesystem>

#include "agents/geolocation_agent_node.h"
#include "agents/splam_agent_node.h"
#include "igmpc/dds/fastdds_transport.h"
#include "igmpc/runtime_cli/runtime_flags.h"
#include "igmpc/scenario/run_record_io.h"

int main(int argc, char** argv) {
  using namespace igmpc;
  CLI::App app{
      "igmpc-agent: one robot of a distributed mission. Geolocation: sends its information "
      "contributions to the coordinator and forwards its plan as commands, falling back to its "
      "own greedy plan when no plan comes in time. SPLAM: runs its own EKF-SLAM and planner and "
      "writes DIR/run.json."};
  runtime::RuntimeFlags flags;
  runtime::addRuntimeFlags(app, flags, "igmpc-agent");
  int robot = -1;
  app.add_option("--robot", robot, "Robot id of the scenario this agent flies")->required();
  runtime::AgentNodeOptions options;
  app.add_option("--plan-timeout", options.plan_timeout_seconds,
                 "Lockstep: wait this long for a plan from a live coordinator before falling "
                 "back [s]")
      ->capture_default_str();
  app.add_option("--absent-coordinator-timeout", options.absent_coordinator_seconds,
                 "Without a live coordinator, fall back this long after the pose arrived [s]")
      ->capture_default_str();
  app.add_option("--startup-grace", options.startup_grace_seconds,
                 "The coordinator counts as absent only after the agent has been in the mission "
                 "this long [s]")
      ->capture_default_str();
  app.add_option("--liveliness-timeout", options.liveliness_timeout_seconds,
                 "A process silent for this long is not live [s]")
      ->capture_default_str();
  if (const std::optional<int> code = runtime::parseCommandLine(app, argc, argv)) return *code;

  return runtime::runProcess(flags, [&] {
    const Scenario scenario = runtime::loadRuntimeScenario(flags);
    options.robot = RobotId(robot);
    options.mode = runtime::stepMode(flags);
    options.rejoin_after_seconds = flags.rejoin_after_seconds;
    dds::FastDdsTransport transport(
        runtime::fastDdsOptions(flags, "igmpc-agent-" + std::to_string(robot)));
    const std::filesystem::path out(flags.out);
    const std::string report_file = "agent-" + std::to_string(robot) + ".json";
    if (const auto* geolocation = std::get_if<GeolocationMissionConfig>(&scenario.mission)) {
      runtime::GeolocationAgentNode node(*geolocation, transport, options);
      const runtime::AgentReport report = node.run();
      if (!flags.out.empty()) runtime::writeAgentReport(report, out / report_file);
      return report.completed ? 0 : 3;
    }
    runtime::SplamAgentNode node(std::get<SplamMissionConfig>(scenario.mission), transport,
                                 options);
    const RecordProvenance provenance = runtime::runtimeProvenance(flags);
    const runtime::AgentReport report = node.run();
    if (!flags.out.empty()) {
      runtime::writeAgentReport(report, out / report_file);
      if (report.completed || report.stopped) {  // stopped: marked interrupted
        MissionRecord record = node.record();
        record.provenance = provenance;
        writeRunRecord(record, out / "run.json");
      }
    }
    return report.completed ? 0 : 3;
  });
}
