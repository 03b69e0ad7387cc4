// `igmpc report RUN_JSON [--out DIR]`: figures and report.html for a run record, for example one
// written by the distributed coordinator.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "igmpc/report/objective_figure.h"
#include "igmpc/report/path_figure.h"
#include "igmpc/report/run_report.h"
#include "igmpc/report/text_escaping.h"
#include "igmpc/report/text_file.h"
#include "igmpc/scenario/run_record_io.h"
#include "subcommand_registry.h"

namespace igmpc::cli {
namespace {

struct ReportRequest {
  std::string run_json;
  std::string out;
};

void addReportCommand(CLI::App& app) {
  auto request = std::make_shared<ReportRequest>();
  CLI::App* command =
      app.add_subcommand("report", "Write paths.svg, objective.svg and report.html for a run.json");
  command->add_option("RUN_JSON", request->run_json, "A run record (docs/run-record.md)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--out", request->out, "Output directory (default: beside RUN_JSON)");
  command->callback([request]() {
    MissionRecord record;
    try {
      record = readRunRecord(request->run_json);
    } catch (const std::exception& error) {
      throw CommandFailure(2, error.what());
    }
    const std::filesystem::path out = request->out.empty()
                                          ? std::filesystem::path(request->run_json).parent_path()
                                          : std::filesystem::path(request->out);
    try {
      writeTextFile((out / "paths.svg").string(), pathFigureSvg(record));
      writeTextFile((out / "objective.svg").string(), objectiveFigureSvg(record));
      writeTextFile((out / "report.html").string(),
                    runReportHtml(record, {{{"run record", request->run_json}}, {}, {}, ""}));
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
