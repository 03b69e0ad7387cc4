// SPDX-License-Identifier: Apache-2.0
// igmpc-viewer: the live view of a running geolocation fleet, or the replay of a run.json
// (docs/viewer.md). Joins the DDS domain read-only: it publishes nothing but, with --announce,
// its own heartbeat.
#include <CLI/CLI.hpp>
#include <iostream>

#include "igmpc/core/error.h"
#include "igmpc/dds/fastdds_transport.h"
#include "igmpc/logging.h"
#include "igmpc/runtime_cli/runtime_flags.h"
#include "igmpc/scenario/run_record_io.h"
#include "services/viewer/live_viewer.h"
#include "services/viewer/replay_viewer.h"

int main(int argc, char** argv) {
  using namespace igmpc;
  CLI::App app{
      "igmpc-viewer: watches a geolocation mission read-only and serves its live view on a local "
      "web page (http://ADDRESS:PORT/) and over the Foxglove WebSocket protocol on the same "
      "port; or replays a run.json (--replay)."};
  runtime::RuntimeFlags flags;
  runtime::addRuntimeFlags(app, flags, "igmpc-viewer");
  app.get_option("scenario")->required(false);  // not needed with --replay
  viewer::ViewerServerOptions server_options;
  app.add_option("--address", server_options.address, "Address to serve on")->capture_default_str();
  app.add_option("--port", server_options.port, "TCP port to serve on (0: any free port)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  std::string replay_path;
  viewer::ReplayViewerOptions replay_options;
  app.add_option("--replay", replay_path, "Replay this run.json instead of joining a mission")
      ->check(CLI::ExistingFile);
  app.add_option("--speed", replay_options.speed,
                 "Replay: steps per step length (1: the mission's pace, 10: ten times faster)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option(
         "--wait-for-client", replay_options.wait_for_client_seconds,
         "Replay: wait up to this long for a first page or subscribed Foxglove client before "
         "the first step [s]")
      ->check(CLI::NonNegativeNumber);
  bool exit_when_done = false;
  app.add_flag("--exit-when-done", exit_when_done,
               "End after the mission's (or the replay's) last step instead of serving until "
               "SIGINT or SIGTERM");
  viewer::LiveViewerOptions live_options;
  app.add_flag("--announce", live_options.announce,
               "Publish this viewer's heartbeat, which says when the viewer hears every process "
               "of the mission and every writer it reads; a simulator started with "
               "--wait-for-viewer holds step 0 until then, so the view has every step. Without "
               "it the viewer writes nothing");
  if (const std::optional<int> code = runtime::parseCommandLine(app, argc, argv)) return *code;

  return runtime::runProcess(flags, [&] {
    if (replay_path.empty() && flags.scenario_path.empty()) {
      throw InvalidArgument("igmpc-viewer: give the mission's SCENARIO file, or --replay run.json");
    }
    // Checked before the server listens: a bad file is a usage error, not a served error.
    std::optional<viewer::RunReplay> replay;
    if (!replay_path.empty()) replay.emplace(readRunRecord(replay_path), replay_path);
    viewer::ViewerServer server(server_options);
    // The URL on stdout, one line, for launch-local.sh and the user.
    std::cout << "igmpc-viewer: http://" << server_options.address << ":" << server.port() << "/"
              << std::endl;
    log()->info("viewer: serving http://{}:{}/ (Foxglove: ws://{}:{})", server_options.address,
                server.port(), server_options.address, server.port());
    if (replay) {
      replay_options.exit_when_done = exit_when_done;
      return viewer::runReplayViewer(*replay, server, replay_options);
    }
    const Scenario scenario = runtime::loadRuntimeScenario(flags);
    const auto* mission = std::get_if<GeolocationMissionConfig>(&scenario.mission);
    if (mission == nullptr) {
      throw InvalidArgument(scenario.source + ": the viewer shows geolocation missions only");
    }
    dds::FastDdsTransport transport(runtime::fastDdsOptions(flags, "igmpc-viewer"));
    live_options.exit_when_finished = exit_when_done;
    return viewer::runLiveViewer(*mission, transport, server, live_options);
  });
}
