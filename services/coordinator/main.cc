// SPDX-License-Identifier: Apache-2.0
// igmpc-coordinator: the fusion centre and central planner of a distributed geolocation mission
// (docs/runtime.md).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>

#include "igmpc/dds/fastdds_transport.h"
#include "igmpc/logging.h"
#include "igmpc/runtime_cli/runtime_flags.h"
#include "igmpc/scenario/run_record_io.h"
#include "services/coordinator/geolocation_coordinator_node.h"

#if defined(IGMPC_HAVE_IPOPT_REFINER)
#include "igmpc/refine/ipopt_geolocation_refiner.h"
#endif

int main(int argc, char** argv) {
  using namespace igmpc;
  CLI::App app{
      "igmpc-coordinator: fuses every agent's contributions exactly once, publishes the fused "
      "estimates, plans centrally (EETS, optionally refined by Ipopt) and publishes each robot's "
      "plan; writes DIR/run.json as `igmpc run` does."};
  runtime::RuntimeFlags flags;
  runtime::addRuntimeFlags(app, flags, "igmpc-coordinator");
  std::string refine;
  app.add_option("--refine", refine,
                 "Refine each EETS plan with Ipopt (Section 3.3.2); default: the scenario's")
      ->check(CLI::IsMember({"ipopt", "none"}));
  runtime::CoordinatorNodeOptions options;
  app.add_option("--contribution-timeout", options.contribution_timeout_seconds,
                 "Lockstep: fuse a step without the contributions still missing after this "
                 "long [s]")
      ->capture_default_str();
  app.add_option("--liveliness-timeout", options.liveliness_timeout_seconds,
                 "A process silent for this long is not live [s]")
      ->capture_default_str();
  app.add_flag("--standby", options.standby,
               "Run as the hot standby: fuse and plan every step as the coordinator does; agents "
               "follow its plans when the coordinator is dead or hung (docs/reliability.md). Give "
               "it its own --out");
  if (const std::optional<int> code = runtime::parseCommandLine(app, argc, argv)) return *code;

  return runtime::runProcess(flags, [&] {
    Scenario scenario = runtime::loadRuntimeScenario(flags);
    auto* mission = std::get_if<GeolocationMissionConfig>(&scenario.mission);
    if (mission == nullptr) {
      throw InvalidArgument(scenario.source +
                            ": the coordinator serves geolocation missions; a SPLAM mission runs "
                            "with the simulator and one agent only");
    }
    if (!refine.empty()) mission->planner.refine = refine == "ipopt";
    std::unique_ptr<GeolocationRefiner> refiner;
    if (mission->planner.refine) {
#if defined(IGMPC_HAVE_IPOPT_REFINER)
      refiner = std::make_unique<IpoptGeolocationRefiner>();
#else
      throw InvalidArgument("--refine ipopt: built without the Ipopt refiner (igmpc::refine)");
#endif
    }
    options.mode = runtime::stepMode(flags);
    options.rejoin_after_seconds = flags.rejoin_after_seconds;
    const dds::FastDdsOptions transport_options =
        runtime::fastDdsOptions(flags, "igmpc-coordinator");
    options.mission_tag = transport_options.mission;
    // Step by step, so that the process restarted with the same --out goes on from it.
    options.journal_path = runtime::journalPath(flags, "coordinator");
    dds::FastDdsTransport transport(transport_options);
    runtime::GeolocationCoordinatorNode node(*mission, transport, options, refiner.get());
    const RecordProvenance provenance = runtime::runtimeProvenance(flags);
    const runtime::CoordinatorReport report = node.run();
    if (!flags.out.empty()) {
      const std::filesystem::path out(flags.out);
      runtime::writeCoordinatorReport(report, out / "coordinator.json");
      if (node.record()) {  // completed, or stopped: marked interrupted
        MissionRecord record = *node.record();
        record.provenance = provenance;
        writeRunRecord(record, out / "run.json");
        log()->info("coordinator: wrote {}", (out / "run.json").string());
      } else {
        log()->warn("coordinator: no run.json: {}",
                    report.stopped ? "stopped before the mission started here"
                                   : "the mission ended here before its last step");
      }
    }
    return report.completed ? 0 : 3;
  });
}
