// SPDX-License-Identifier: Apache-2.0
// igmpc-fault-injector (test tool): publishes contributions no correct agent sends on the real
// contribution topic of a domain, for the system test that proves the coordinator counts and
// drops them. One of each: a NaN information vector, an unknown target id, 8 information numbers
// instead of 9, and a replayed step 0 (contributions start at step 1). It publishes at once (the
// topic is transient local) and exits once a reader has matched, acknowledged and gone away.
// With --secure DIR it joins as identity --identity of that folder (possibly one made by another
// CA, or an agent's claiming another robot), writing in --partition (default: the identity's).
// --scenario, --run-id and --steps name the attacked mission (its tag: mission_identity.h).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <limits>

#include "igmpc/dds/fault_injector.h"
#include "igmpc/logging.h"
#include "igmpc/runtime/contribution_ledger.h"
#include "igmpc/runtime/mission_identity.h"
#include "igmpc/runtime/publisher_partition.h"
#include "igmpc/scenario/input_file.h"
#include "igmpc/scenario/scenario_overrides.h"
#include "igmpc/scenario/shipped_files.h"

int main(int argc, char** argv) {
  using namespace igmpc;
  CLI::App app{"igmpc-fault-injector: publishes four bad contributions (test tool)"};
  dds::FastDdsOptions options;
  int step = 1;
  int robot = 0;
  int target = 0;
  double wait_seconds = 60.0;
  app.add_option("--domain", options.domain_id, "DDS domain id")->required();
  app.add_option("--qos", options.profiles_file, "QoS profiles file");
  app.add_option("--step", step, "Step of the NaN sample (choose one not yet fused)");
  app.add_option("--robot", robot, "A robot id of the scenario");
  app.add_option("--target", target, "A target id of the scenario");
  app.add_option("--wait", wait_seconds, "Wait at most this long for the coordinator [s]");
  app.add_option("--secure", options.security_dir,
                 "DDS-Security folder (deploy/security/make-test-pki.sh)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--identity", options.security_identity,
                 "With --secure: whose certificate and permissions (agent-<id>, ...)");
  CLI::Option* partition_flag =
      app.add_option("--partition", options.partition,
                     "With --secure: the partition to write in (default the identity's)");
  std::string scenario_path;
  std::string run_id;
  app.add_option("--scenario", scenario_path,
                 "The attacked mission's scenario file (with --run-id: its mission tag, so the "
                 "samples reach its validation instead of being dropped as another mission's)");
  app.add_option("--run-id", run_id, "The attacked mission's --run-id");
  int steps = 0;
  app.add_option("--steps", steps, "The attacked mission's --steps override, if it has one");
  CLI11_PARSE(app, argc, argv);
  options.participant_name = "igmpc-fault-injector";
  try {
    if (!scenario_path.empty()) {
      ScenarioOverrides overrides;  // as the runtime binaries take them (runtime_flags.h)
      if (steps > 0) overrides.steps = steps;
      options.mission = runtime::missionTag(
          readInputFile(resolveShippedPath(scenario_path), kMaxScenarioBytes, "a scenario"),
          overridesText(overrides), run_id);
    }
    if (!options.security_dir.empty() && partition_flag->count() == 0) {
      options.partition = runtime::identityPartition(options.security_identity);
    }
    dds::FaultInjector injector(options);
    runtime::ContributionSample sample;
    // Numbers of the step no agent uses (an agent numbers a step's samples from the block's start).
    sample.sequence_number =
        runtime::firstSequenceNumber(step) + runtime::kSequenceNumbersPerStep - 8;
    sample.contribution.robot = RobotId(robot);
    sample.contribution.target = TargetId(target);
    sample.contribution.step = step;
    sample.contribution.information = Eigen::Matrix3d::Identity();
    sample.contribution.information_vector = Eigen::Vector3d::Ones();

    runtime::ContributionSample nan = sample;
    nan.contribution.information_vector(1) = std::numeric_limits<double>::quiet_NaN();
    injector.publishContribution(nan);
    runtime::ContributionSample unknown = sample;
    unknown.sequence_number += 1;
    unknown.contribution.target = TargetId(999'999);
    injector.publishContribution(unknown);
    runtime::ContributionSample wrong_size = sample;
    wrong_size.sequence_number += 2;
    injector.publishContributionWithInformationSize(wrong_size, 8);
    runtime::ContributionSample replayed = sample;
    replayed.sequence_number += 3;
    replayed.contribution.step = 0;
    injector.publishContribution(replayed);
    log()->info("fault injector: 4 bad contributions published");
    // Transient local: a reader that matches later still receives them, as long as this writer
    // lives. Stay until the reader (the coordinator) has come and gone.
    const auto wait = std::chrono::milliseconds(static_cast<long>(wait_seconds * 1000.0));
    if (!injector.waitForReaders(1, wait)) {
      log()->error("fault injector: no contribution reader matched");
      return 1;
    }
    const bool acknowledged = injector.flush(std::chrono::seconds(10));
    if (!injector.waitUntilUnmatched(std::chrono::seconds(300))) {
      log()->error("fault injector: the reader did not go away");
      return 1;
    }
    log()->info("fault injector: the reader matched{} and went away",
                acknowledged ? ", acknowledged" : "");
    return acknowledged ? 0 : 1;
  } catch (const std::exception& error) {
    log()->error("fault injector: {}", error.what());
    return 1;
  }
}
