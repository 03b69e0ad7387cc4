// SPDX-License-Identifier: Apache-2.0
// `igmpc report RUN_JSON [--out DIR]`: figures and report.html for a run record, for example one
// written by the distributed coordinator.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "igmpc/report/objective_figure.h"
#include "igmpc/report/path_figure.h"
#include "igmpc/report/run_report.h"
#include "igmpc/report/text_escaping.h"
#include "igmpc/report/text_file.h"
#include "igmpc/scenario/run_record_io.h"
#include "igmpc/scenario/scenario_overrides.h"
#include "run_command.h"
#include "subcommand_registry.h"

namespace igmpc::cli {
namespace {

struct ReportRequest {
  std::string run_json;
  std::string out;
  bool allow_gaps = false;
};

// "3, 4 and 7-9": steps for a message.
std::string stepList(std::vector<int> steps) {
  std::sort(steps.begin(), steps.end());
  std::string text;
  for (std::size_t i = 0; i < steps.size();) {
    std::size_t j = i;
    while (j + 1 < steps.size() && steps[j + 1] == steps[j] + 1) ++j;
    if (!text.empty()) text += ", ";
    text += std::to_string(steps[i]) + (j > i ? "-" + std::to_string(steps[j]) : "");
    i = j + 1;
  }
  return text;
}

void addReportCommand(CLI::App& app) {
  auto request = std::make_shared<ReportRequest>();
  CLI::App* command =
      app.add_subcommand("report", "Write paths.svg, objective.svg and report.html for a run.json");
  command
      ->add_option("RUN", request->run_json,
                   "A run record (docs/run-record.md), or the folder holding its run.json")
      ->required()
      ->check(CLI::ExistingPath);
  command->add_option("--out", request->out, "Output directory (default: beside RUN_JSON)");
  command->add_flag("--allow-gaps", request->allow_gaps,
                    "Report a record with missing steps too (a distributed run whose restarted "
                    "coordinator could not recover every step; docs/run-record.md, \"Gaps\")");
  command->callback([request]() {
    if (std::filesystem::is_directory(request->run_json)) {
      request->run_json = (std::filesystem::path(request->run_json) / "run.json").string();
    }
    MissionRecord record;
    try {
      record = readRunRecord(request->run_json);
    } catch (const std::exception& error) {
      throw CommandFailure(2, error.what());
    }
    // The Parameters section igmpc run showed, from the scenario the record says it ran.
    ReportParameters parameters{{"run record", request->run_json}};
    if (!record.provenance.scenario_text.empty()) {
      try {
        const RecordProvenance& provenance = record.provenance;
        const Scenario scenario =
            applyOverrides(parseScenario(provenance.scenario_text, provenance.scenario_path),
                           parseOverridesText(provenance.overrides));
        parameters = scenarioParameters(scenario);
        parameters.emplace_back("run record", request->run_json);
        parameters.emplace_back("made by", "igmpc " + provenance.igmpc_version + " (commit " +
                                               provenance.commit + ", " + provenance.tree +
                                               " tree, " + provenance.build_type + ")");
        parameters.emplace_back("command", provenance.command_line);
        parameters.emplace_back("started", provenance.started_at_utc);
      } catch (const ScenarioError& error) {
        throw CommandFailure(2, request->run_json + ": provenance: " + error.what());
      }
    }
    std::string gaps;
    if (!record.missing_steps.empty()) {
      gaps = "steps " + stepList(record.missing_steps) +
             " of this record are missing: their poses repeat the last known step and their "
             "observations are left out (a restarted coordinator could not recover them)";
      if (!request->allow_gaps) {
        throw CommandFailure(2, request->run_json + ": " + gaps +
                                    "; refusing to report it as a whole mission (--allow-gaps "
                                    "reports it with that warning)");
      }
    }
    const std::filesystem::path out = request->out.empty()
                                          ? std::filesystem::path(request->run_json).parent_path()
                                          : std::filesystem::path(request->out);
    try {
      writeTextFile((out / "paths.svg").string(), pathFigureSvg(record));
      writeTextFile((out / "objective.svg").string(), objectiveFigureSvg(record));
      writeTextFile(
          (out / "report.html").string(),
          runReportHtml(record,
                        {parameters, {}, {}, gaps.empty() ? "" : "Warning: " + gaps + "."}));
    } catch (const std::exception& error) {
      throw CommandFailure(1, error.what());
    }
    std::printf("report       %s\n",
                report::escapeForTerminal((out / "report.html").string()).c_str());
  });
}

const SubcommandRegistration kReportRegistration("report", addReportCommand);

}  // namespace
}  // namespace igmpc::cli
