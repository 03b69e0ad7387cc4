// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "igmpc/dds/fastdds_options.h"
#include "igmpc/mission/record_provenance.h"
#include "igmpc/runtime/step_mode.h"
#include "igmpc/scenario/cli/override_flags.h"
#include "igmpc/scenario/scenario.h"
#include "igmpc/scenario/scenario_overrides.h"

namespace igmpc::runtime {

/// Flags every runtime process takes: the scenario, the DDS domain and QoS, the step mode, the
/// output folder, and the scenario overrides of `igmpc run` (so a distributed run and
/// `igmpc run` with the same flags are the same mission).
struct RuntimeFlags {
  std::string scenario_path;
  int domain = -1;  ///< -1: $IGMPC_DDS_DOMAIN, else 0.
  std::string qos;  ///< QoS profiles file; empty: $FASTRTPS_DEFAULT_PROFILES_FILE or built-in.
  std::string network = "shm";  ///< "shm" (shared memory + UDP) or "udp" (UDPv4 only).
  std::string mode = "lockstep";
  std::string out;  ///< Output folder; empty: none written.
  std::string log_level = "info";
  /// DDS-Security folder (deploy/security/make-test-pki.sh); empty: security off.
  std::string secure;
  /// --inject-*: datagram faults for the fault tests (need --network udp).
  dds::DatagramFaults datagram_faults;
  /// --rejoin-after: before the mission starts, rejoin the domain as a new participant when a
  /// needed peer is still not heard after this long [s] (runtime::StartupRejoin); 0: never.
  double rejoin_after_seconds = 15.0;
  /// --run-id: names this launch, so two launches of one scenario and seed on one domain are
  /// two missions (mission_identity.h). Every process of a mission must be given the same.
  std::string run_id;

  /// --strategy, --horizon, --max-doublings, --options, --steps, --seed, as `igmpc run` takes
  /// them (the coordinator's --refine is its own flag).
  OverrideFlags overrides;
};

/// Adds the positional SCENARIO and the common flags to `app`, and `--version`, which prints
/// versionLine(program) (igmpc/build_info/build_info.h).
void addRuntimeFlags(CLI::App& app, RuntimeFlags& flags, const std::string& program);

/// Parses the command line. Returns the exit code if the process should end now: 0 after
/// --help or --version (printed on stdout), 2 after a usage error such as a missing --robot
/// (printed on stderr; the exit-code convention of README.md); std::nullopt to go on.
std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv);

/// The scenario with the override flags applied. Throws ScenarioError.
Scenario loadRuntimeScenario(const RuntimeFlags& flags);

/// The provenance of the run record this process writes (recordProvenance): the scenario file
/// and the overrides of these flags. Throws InputFileError if the file cannot be read.
RecordProvenance runtimeProvenance(const RuntimeFlags& flags);

/// How to join the domain, named `participant_name` in discovery tools ("igmpc-simulator",
/// "igmpc-coordinator", "igmpc-agent-<id>"). With --secure the name without "igmpc-" is the
/// security identity, whose files in the folder are used and whose partition its writers
/// publish in (publisher_partition.h); the readers subscribe to the scenario's robots' partitions.
/// Throws ScenarioError if --secure is given and the scenario does not load, InvalidArgument if
/// an --inject-* fault is given without --network udp.
dds::FastDdsOptions fastDdsOptions(const RuntimeFlags& flags, const std::string& participant_name);

/// The tag of the mission these flags name (mission_identity.h): the scenario file's text, the
/// override flags given and the run id. Throws InputFileError if the file cannot be read.
std::uint64_t missionTag(const RuntimeFlags& flags);

/// Where the process `name` ("coordinator", "simulator") keeps its journal (runtime::StepJournal):
/// <name>-journal.jsonl in --out, which it creates; empty without --out (no journal).
std::string journalPath(const RuntimeFlags& flags, const std::string& name);

StepMode stepMode(const RuntimeFlags& flags);

/// Runs a process's body after setting the log level and the SIGINT/SIGTERM handlers, and turns
/// what escapes it into an exit code with one line on stderr: 2 for a bad scenario or flag
/// (ScenarioError, InvalidArgument), 1 for anything else. A body that ends unsuccessfully
/// after a SIGINT (Ctrl-C) exits 130; after a SIGTERM its own code stands (3: incomplete).
int runProcess(const RuntimeFlags& flags, const std::function<int()>& body);

}  // namespace igmpc::runtime
