// SPDX-License-Identifier: Apache-2.0
#include "igmpc/runtime_cli/runtime_flags.h"

#include <csignal>
#include <cstdlib>
#include <filesystem>

#include "igmpc/build_info/build_info.h"
#include "igmpc/build_info/record_provenance.h"
#include "igmpc/core/error.h"
#include "igmpc/logging.h"
#include "igmpc/report/text_escaping.h"
#include "igmpc/runtime/mission_identity.h"
#include "igmpc/runtime/publisher_partition.h"
#include "igmpc/runtime/stop_signal.h"
#include "igmpc/scenario/input_file.h"
#include "igmpc/scenario/scenario_overrides.h"
#include "igmpc/scenario/shipped_files.h"

namespace igmpc::runtime {
namespace {

constexpr const char* kHiddenGroup = "";  // CLI11 leaves options of the empty group out of --help
constexpr const char* kFaultGroup = "Fault injection (fault tests; docs/reliability.md)";

}  // namespace

void addRuntimeFlags(CLI::App& app, RuntimeFlags& flags, const std::string& program) {
  app.set_version_flag("--version", versionLine(program),
                       "Print the version, git commit, tree state and build type, and exit");
  // Usage errors quote the values they refuse: escaped like every other message (runProcess).
  app.failure_message([](const CLI::App* failed, const CLI::Error& error) {
    const std::string raw = error.what();
    return report::escapeForTerminal(raw) +
           CLI::FailureMessage::simple(failed, error).substr(raw.size());
  });
  app.add_option("scenario", flags.scenario_path,
                 "Scenario file in Protobuf text format (docs/scenarios.md)")
      ->required();
  app.add_option("--domain", flags.domain,
                 "DDS domain id in [0, 232]; default $IGMPC_DDS_DOMAIN, else 0. Every process of "
                 "one mission must use the same")
      ->check(CLI::Range(0, 232));
  app.add_option("--qos", flags.qos,
                 "Fast DDS XML QoS profiles (fastdds_profiles.xml: the shipped ones, from any "
                 "folder); default $FASTRTPS_DEFAULT_PROFILES_FILE, else the copy built into the "
                 "binary")
      // A relative name missing from here may be the shipped file (shipped_files.h).
      ->transform([](const std::string& path) { return resolveShippedPath(path); })
      ->check(
          [](const std::string& path) {
            // What Fast DDS would only report as "cannot load": missing, unreadable (and why),
            // not a regular file (a FIFO would block it), or absurdly large.
            try {
              readInputFile(path, kMaxScenarioBytes, "a QoS profiles file");
              return std::string();
            } catch (const InputFileError& error) {
              return std::string(error.what());
            }
          },
          "FILE");
  app.add_option("--network", flags.network,
                 "shm: shared memory between processes of this host plus UDP; udp: UDPv4 only "
                 "(network namespaces, several hosts)")
      ->check(CLI::IsMember({"shm", "udp"}))
      ->capture_default_str();
  app.add_option("--mode", flags.mode,
                 "lockstep: deterministic, the same run as `igmpc run`; realtime: a fixed step "
                 "period (the scenario's step length)")
      ->check(CLI::IsMember({"lockstep", "realtime"}))
      ->capture_default_str();
  app.add_option("--out", flags.out, "Output folder for this process's files (created if missing)");
  app.add_option("--log-level", flags.log_level, "Log level on stderr")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))
      ->capture_default_str();
  app.add_option("--secure", flags.secure,
                 "DDS-Security on: authentication, access control and encryption with the "
                 "certificates, governance and permissions in DIR (deploy/security/"
                 "make-test-pki.sh; docs/security.md). Every process of a mission needs it")
      ->check(CLI::ExistingDirectory);
  // The fault-injection flags are for the fault tests, not for everyday use: --help leaves
  // them out and --help-faults shows them (parseCommandLine).
  app.add_flag("--help-faults")
      ->description("Print the fault-injection flags of the fault tests and exit");
  app.add_option("--inject-delay-ms", flags.datagram_faults.delay_ms,
                 "Deliver every UDP datagram received this long after it arrived "
                 "[ms] (needs --network udp; docs/reliability.md)")
      ->check(CLI::Range(0, 10000))
      ->group(kHiddenGroup);
  app.add_option("--inject-duplicate", flags.datagram_faults.duplicate,
                 "Deliver a received UDP datagram twice with this probability "
                 "(needs --network udp)")
      ->check(CLI::Range(0.0, 1.0))
      ->group(kHiddenGroup);
  app.add_option("--inject-reorder", flags.datagram_faults.reorder,
                 "Hold a received UDP datagram back behind the next one from its "
                 "sender with this probability (needs --network udp)")
      ->check(CLI::Range(0.0, 1.0))
      ->group(kHiddenGroup);
  app.add_option("--inject-seed", flags.datagram_faults.seed,
                 "Seed of the --inject-duplicate and --inject-reorder draws")
      ->transform(CLI::Validator(checkSeedFlag, "SEED"))
      ->capture_default_str()
      ->group(kHiddenGroup);
  app.add_option("--rejoin-after", flags.rejoin_after_seconds,
                 "Before the mission starts: rejoin the DDS domain as a new participant when a "
                 "peer this process needs is still not heard after this long (up to 3 times; "
                 "0: never) [s]")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--run-id", flags.run_id,
                 "Names this launch: processes ignore (and count) samples of a mission with "
                 "another scenario, overrides or run id on their domain. Every process of a "
                 "mission needs the same; deploy/launch-local.sh gives each launch its own");
  flags.overrides.addTo(app, OverrideFlags::Refine::kLeftOut);
}

std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]) != "--help-faults") continue;
    for (CLI::Option* option : app.get_options()) {
      // By its long name: a hidden option has no get_name().
      const std::vector<std::string>& names = option->get_lnames();
      if (!names.empty() && names.front().rfind("inject-", 0) == 0) option->group(kFaultGroup);
    }
    return app.exit(CLI::CallForHelp());
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // CLI11's own codes (106 for a missing required flag, ...) become the convention's 2.
    const int code = app.exit(error);
    return code == 0 ? 0 : 2;
  }
  return std::nullopt;
}

Scenario loadRuntimeScenario(const RuntimeFlags& flags) {
  // A relative path missing from here may be a shipped scenario (shipped_files.h).
  return applyOverrides(loadScenario(resolveShippedPath(flags.scenario_path)),
                        flags.overrides.overrides());
}

RecordProvenance runtimeProvenance(const RuntimeFlags& flags) {
  const std::string path = resolveShippedPath(flags.scenario_path);
  return recordProvenance(path, readInputFile(path, kMaxScenarioBytes, "a scenario"),
                          overridesText(flags.overrides.overrides()));
}

std::uint64_t missionTag(const RuntimeFlags& flags) {
  const std::string text =
      readInputFile(resolveShippedPath(flags.scenario_path), kMaxScenarioBytes, "a scenario");
  return runtime::missionTag(text, overridesText(flags.overrides.overrides()), flags.run_id);
}

dds::FastDdsOptions fastDdsOptions(const RuntimeFlags& flags, const std::string& participant_name) {
  dds::FastDdsOptions options;
  options.mission = missionTag(flags);
  options.domain_id = flags.domain;
  if (options.domain_id < 0) {
    const char* domain = std::getenv("IGMPC_DDS_DOMAIN");
    options.domain_id = domain == nullptr ? 0 : std::atoi(domain);
  }
  options.profiles_file = flags.qos;
  options.participant_profile =
      flags.network == "udp" ? "igmpc_participant_udp" : "igmpc_participant";
  options.participant_name = participant_name;
  if (flags.datagram_faults.any() && flags.network != "udp") {
    throw InvalidArgument(
        "--inject-delay-ms, --inject-duplicate and --inject-reorder need --network udp (they act "
        "in the UDP transport; shared memory would bypass them)");
  }
  options.datagram_faults = flags.datagram_faults;
  if (!flags.secure.empty()) {
    constexpr std::string_view kPrefix = "igmpc-";
    options.security_dir = flags.secure;
    options.security_identity = participant_name.starts_with(kPrefix)
                                    ? participant_name.substr(kPrefix.size())
                                    : participant_name;
    options.partition = identityPartition(options.security_identity);
    const Scenario scenario = loadRuntimeScenario(flags);
    if (const auto* geolocation = std::get_if<GeolocationMissionConfig>(&scenario.mission)) {
      for (const GeolocationUavConfig& uav : geolocation->uavs) options.robots.push_back(uav.id);
    } else {
      options.robots.push_back(std::get<SplamMissionConfig>(scenario.mission).robot);
    }
  }
  return options;
}

std::string journalPath(const RuntimeFlags& flags, const std::string& name) {
  if (flags.out.empty()) return {};
  std::filesystem::create_directories(flags.out);
  return (std::filesystem::path(flags.out) / (name + "-journal.jsonl")).string();
}

StepMode stepMode(const RuntimeFlags& flags) { return parseStepMode(flags.mode); }

int runProcess(const RuntimeFlags& flags, const std::function<int()>& body) {
  try {
    setLogLevel(flags.log_level);
    installStopSignalHandlers();
    const int code = body();
    return code != 0 && stopSignal() == SIGINT ? 130 : code;
  } catch (const ScenarioError& error) {
    log()->error("{}", report::escapeForTerminal(error.what()));
    return 2;
  } catch (const InvalidArgument& error) {
    log()->error("{}", report::escapeForTerminal(error.what()));
    return 2;
  } catch (const std::exception& error) {
    log()->error("{}", report::escapeForTerminal(error.what()));
    return 1;
  }
}

}  // namespace igmpc::runtime
