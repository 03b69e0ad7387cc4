// SPDX-License-Identifier: Apache-2.0
// `igmpc scenario team`: writes a generated scenario (team_scenario.h), the one generator of
// the scaling runs (deploy/scale-test.sh and the scale tests call it).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "igmpc/core/error.h"
#include "igmpc/report/text_file.h"
#include "igmpc/scenario/scenario.h"
#include "igmpc/scenario/team_scenario.h"
#include "subcommand_registry.h"

namespace igmpc::cli {
namespace {

struct TeamRequest {
  TeamScenario spec;
  std::string out;
};

void addScenarioCommand(CLI::App& app) {
  CLI::App* scenario = app.add_subcommand("scenario", "Generate scenario files");
  scenario->require_subcommand(1);
  auto request = std::make_shared<TeamRequest>();
  CLI::App* team = scenario->add_subcommand(
      "team",
      "A geolocation scenario for scaling runs: N UAVs on a circle around M targets on a grid "
      "(docs/performance.md, deploy/scale-test.sh)");
  team->add_option("--uavs", request->spec.uavs, "UAVs (n)")
      ->required()
      ->check(CLI::Range(1, 1000));
  team->add_option("--targets", request->spec.targets, "Targets (m)")
      ->required()
      ->check(CLI::Range(1, 10000));
  team->add_option("--steps", request->spec.steps, "Mission length T_0")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  team->add_option("--strategy", request->spec.strategy, "Control strategy")
      ->capture_default_str()
      ->check(CLI::IsMember({"mpc", "greedy", "fixed", "random"}));
  team->add_option("--horizon", request->spec.horizon, "Horizon N for mpc")
      ->capture_default_str()
      ->check(CLI::Range(1, 12));
  team->add_option("--options", request->spec.options,
                   "Roll options per UAV: the first K of 0, -30, 30 deg")
      ->capture_default_str()
      ->check(CLI::Range(1, 3));
  team->add_option("--out", request->out, "Scenario file to write (default: standard output)");
  team->callback([request] {
    std::string text;
    try {
      text = teamScenarioText(request->spec);
      parseScenario(text, "scale_team");  // what it writes loads
    } catch (const std::exception& error) {
      throw CommandFailure(2, std::string("igmpc scenario team: ") + error.what());
    }
    if (request->out.empty()) {
      std::fputs(text.c_str(), stdout);
      return;
    }
    try {
      writeTextFile(request->out, text);
    } catch (const std::exception& error) {
      throw CommandFailure(1, error.what());
    }
  });
}

const SubcommandRegistration kScenarioRegistration("scenario", addScenarioCommand);

}  // namespace
}  // namespace igmpc::cli
