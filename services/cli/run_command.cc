// SPDX-License-Identifier: Apache-2.0
#include "run_command.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <numeric>
#include <optional>
#include <string>
#include <system_error>

#include "igmpc/build_info/record_provenance.h"
#include "igmpc/core/angles.h"
#include "igmpc/logging.h"
#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/mission/splam_mission.h"
#include "igmpc/report/objective_figure.h"
#include "igmpc/report/path_figure.h"
#include "igmpc/report/run_report.h"
#include "igmpc/report/text_escaping.h"
#include "igmpc/report/text_file.h"
#include "igmpc/scenario/cli/override_flags.h"
#include "igmpc/scenario/input_file.h"
#include "igmpc/scenario/run_record_io.h"
#include "igmpc/scenario/scenario.h"
#include "igmpc/scenario/scenario_overrides.h"
#include "igmpc/scenario/shipped_files.h"
#include "progress_line.h"
#include "subcommand_registry.h"

#if defined(IGMPC_HAVE_IPOPT_REFINER)
#include "igmpc/refine/ipopt_geolocation_refiner.h"
#endif

namespace igmpc::cli {
namespace {

/// What `igmpc run` was asked to do; the Option pointers tell which flags were given.
struct RunRequest {
  std::string scenario_path;
  OverrideFlags overrides;
  std::string out;
  std::string log_level = "info";
};

using Seconds = std::chrono::duration<double>;

std::unique_ptr<GeolocationRefiner> makeRefiner(const Scenario& scenario) {
  const auto* mission = std::get_if<GeolocationMissionConfig>(&scenario.mission);
  if (mission == nullptr || !mission->planner.refine) return nullptr;
#if defined(IGMPC_HAVE_IPOPT_REFINER)
  return std::make_unique<IpoptGeolocationRefiner>();
#else
  throw CommandFailure(2, scenario.source +
                              ": refine ipopt: this igmpc was built without the Ipopt refiner "
                              "(igmpc::refine); use --refine none");
#endif
}

std::atomic<bool> stop_requested{false};
std::atomic<int> stop_signal{0};

void onStopSignal(int signal) {
  int none = 0;
  stop_signal.compare_exchange_strong(none, signal);
  stop_requested.store(true);
}

/// SIGINT and SIGTERM raise a flag for as long as it lives (the mission stops after the step
/// under way), then the handlers before are restored.
class StopSignals {
 public:
  StopSignals() {
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous_interrupt_);
    sigaction(SIGTERM, &action, &previous_terminate_);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  ~StopSignals() {
    sigaction(SIGINT, &previous_interrupt_, nullptr);
    sigaction(SIGTERM, &previous_terminate_, nullptr);
  }
  const std::atomic<bool>* flag() const { return &stop_requested; }
  int signal() const { return stop_signal.load(); }

 private:
  struct sigaction previous_interrupt_ {};
  struct sigaction previous_terminate_ {};
};

std::uint64_t seedOf(const Scenario& scenario) {
  return std::visit([](const auto& mission) { return mission.seed; }, scenario.mission);
}

void printSummary(const MissionRecord& record, const std::string& run_json, double wall_seconds) {
  const std::vector<double>& planning = record.planning_seconds;
  const double total = std::accumulate(planning.begin(), planning.end(), 0.0);
  const double mean = planning.empty() ? 0.0 : total / static_cast<double>(planning.size());
  const double max = planning.empty() ? 0.0 : *std::max_element(planning.begin(), planning.end());
  std::printf("scenario     %s (%s)\n", record.scenario.c_str(), record.mission.c_str());
  std::printf("strategy     %s, horizon %d, %d options, seed %llu\n", record.strategy.c_str(),
              record.horizon, record.options, static_cast<unsigned long long>(record.seed));
  std::printf("steps        %d of %g s\n", record.steps, record.step_seconds);
  std::printf("final        %s = %.6g\n", record.final_objective_name.c_str(),
              record.final_objective_value);
  std::printf(
      "violations   %d steps broke a constraint, %d infeasible steps, %d planner timeouts\n",
      record.constraint_violations, record.infeasible_steps, record.planner_timeouts);
  if (record.mission == "geolocation") {
    std::printf(
        "             UAV-steps: %d avoidable, %d start inside a zone, %d estimate jump, "
        "%d outside the area\n",
        record.violations.avoidable, record.violations.start_inside,
        record.violations.estimate_jump, record.violations.area);
  }
  std::printf("doublings    %d\n", record.horizon_doublings);
  if (record.refinements_tried > 0) {
    std::printf("refinements  %d tried, %d accepted\n", record.refinements_tried,
                record.refinements_accepted);
  }
  std::printf("planning     mean %.4g ms, max %.4g ms per step (wall %s)\n", 1e3 * mean, 1e3 * max,
              durationText(wall_seconds).c_str());
  std::printf("run record   %s\n", report::escapeForTerminal(run_json).c_str());
}

void run(const RunRequest& request) {
  setLogLevel(request.log_level);
  Scenario scenario;
  RecordProvenance provenance;
  try {
    const std::string path = resolveShippedPath(request.scenario_path);
    scenario = applyOverrides(loadScenario(path), request.overrides.overrides());
    provenance = recordProvenance(path, readInputFile(path, kMaxScenarioBytes, "a scenario"),
                                  overridesText(request.overrides.overrides()));
  } catch (const ScenarioError& error) {
    throw CommandFailure(2, error.what());
  } catch (const InputFileError& error) {
    throw CommandFailure(2, error.what());
  }
  const std::unique_ptr<GeolocationRefiner> refiner = makeRefiner(scenario);
  const PlannerSettings& settings = plannerSettings(scenario);

  // The folder is made before the run so a long mission cannot fail only at its end.
  const std::filesystem::path out =
      request.out.empty() ? std::filesystem::path("runs") /
                                (scenarioName(scenario) + "-" + strategyName(settings.strategy) +
                                 "-" + std::to_string(seedOf(scenario)))
                          : std::filesystem::path(request.out);
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error) throw CommandFailure(1, out.string() + ": cannot create: " + error.message());
  const std::string run_json = (out / "run.json").string();

  log()->info("running {} ({}) with {}, writing {}", scenarioName(scenario), missionKind(scenario),
              strategyName(settings.strategy), report::escapeForTerminal(run_json));
  if (const auto* geolocation = std::get_if<GeolocationMissionConfig>(&scenario.mission)) {
    for (const std::string& warning : startInsideZoneWarnings(*geolocation)) {
      log()->warn("{}: {}", report::escapeForTerminal(scenario.source), warning);
    }
  }
  ProgressLine progress(scenarioName(scenario) + " " + strategyName(settings.strategy), "step");
  const auto start = std::chrono::steady_clock::now();
  // Ctrl-C (or SIGTERM) ends the mission after the step under way: the steps done are written,
  // marked interrupted, and igmpc exits 130 (3 after a SIGTERM).
  const StopSignals stop;
  MissionRecord record;
  if (const auto* geolocation = std::get_if<GeolocationMissionConfig>(&scenario.mission)) {
    record = runGeolocationMission(*geolocation, refiner.get(), std::ref(progress), stop.flag());
  } else {
    record = runSplamMission(std::get<SplamMissionConfig>(scenario.mission), std::ref(progress),
                             stop.flag());
  }
  const double wall = Seconds(std::chrono::steady_clock::now() - start).count();
  record.provenance = provenance;
  try {
    writeRunRecord(record, run_json);
    // Figures a person would rather look at than read (Figures 1 and 3 of the paper).
    writeTextFile((out / "paths.svg").string(), pathFigureSvg(record));
    writeTextFile((out / "objective.svg").string(), objectiveFigureSvg(record));
    writeTextFile((out / "report.html").string(),
                  runReportHtml(record, {scenarioParameters(scenario), {}, {}, ""}));
  } catch (const std::runtime_error& failure) {
    throw CommandFailure(1, failure.what());
  }
  printSummary(record, run_json, wall);
  std::printf("report       %s\n",
              report::escapeForTerminal((out / "report.html").string()).c_str());
  if (record.interrupted) {
    throw CommandFailure(stop.signal() == SIGTERM ? 3 : 130,
                         "igmpc run: interrupted after " + std::to_string(record.steps) + " of " +
                             std::to_string(record.planned_steps) + " steps; " + run_json +
                             " holds them, marked interrupted");
  }
}

}  // namespace

ReportParameters scenarioParameters(const Scenario& scenario) {
  ReportParameters parameters{{"scenario file", scenario.source}};
  const PlannerSettings& settings = plannerSettings(scenario);
  parameters.emplace_back(
      "planner",
      strategyName(settings.strategy) + ", N = " + std::to_string(settings.horizon) +
          ", max doublings " + std::to_string(settings.max_doublings) +
          (settings.team_search == TeamSearch::kAuto
               ? ""
               : ", team search " + teamSearchName(settings.team_search)) +
          (settings.threads > 1 ? ", " + std::to_string(settings.threads) + " threads" : "") +
          (settings.refine ? ", Ipopt refinement" : ""));
  if (const auto* geolocation = std::get_if<GeolocationMissionConfig>(&scenario.mission)) {
    parameters.emplace_back("step", std::to_string(geolocation->step_seconds) + " s, " +
                                        std::to_string(geolocation->steps) + " steps");
    for (const GeolocationUavConfig& uav : geolocation->uavs) {
      char text[256];
      std::snprintf(text, sizeof(text),
                    "start (%.0f, %.0f) m, altitude %.0f m, heading %.0f deg, speed %.0f m/s, "
                    "bank limit %.0f deg, half FOV %.1f deg, noise %.2f/%.2f deg",
                    uav.initial_pose.x, uav.initial_pose.y, uav.initial_pose.altitude,
                    radiansToDegrees(uav.initial_pose.heading), uav.model.speed,
                    radiansToDegrees(uav.model.bank_limit),
                    radiansToDegrees(uav.camera.half_field_of_view),
                    radiansToDegrees(uav.camera.bearing_stddev),
                    radiansToDegrees(uav.camera.elevation_stddev));
      parameters.emplace_back("UAV " + std::to_string(uav.id.value), text);
    }
    parameters.emplace_back("safety distance", std::to_string(geolocation->safety_distance) + " m");
  } else {
    const auto& splam = std::get<SplamMissionConfig>(scenario.mission);
    parameters.emplace_back("step", std::to_string(splam.step_seconds) + " s, " +
                                        std::to_string(splam.steps) + " steps");
    parameters.emplace_back("features", std::to_string(splam.features.size()));
    parameters.emplace_back(
        "sensor", "range " + std::to_string(splam.sensor.max_range) + " m, half FOV " +
                      std::to_string(radiansToDegrees(splam.sensor.half_field_of_view)) + " deg");
  }
  return parameters;
}

void addRunCommand(CLI::App& app) {
  auto request = std::make_shared<RunRequest>();
  CLI::App* command = app.add_subcommand(
      "run",
      "Run one scenario in this process and write DIR/run.json (docs/run-record.md). Flags "
      "override the scenario file's values.");
  command
      ->add_option("scenario", request->scenario_path,
                   "Scenario file in Protobuf text format (docs/scenarios.md)")
      ->required()
      ->type_name("SCENARIO");
  request->overrides.addTo(*command, OverrideFlags::Refine::kIncluded);
  command
      ->add_option("--out", request->out,
                   "Output folder (created if missing); default "
                   "runs/<scenario-name>-<strategy>-<seed>")
      ->type_name("DIR");
  command
      ->add_option("--log-level", request->log_level,
                   "Log level on stderr; above info also silences the progress line")
      ->type_name("L")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "off"}))
      ->capture_default_str();
  command->footer(
      "Prints a summary on stdout and progress on stderr. Exit codes: 0 done, 2 bad scenario or "
      "flag (one line on stderr), 1 failure while running or writing, 130 interrupted by "
      "SIGINT and 3 stopped by SIGTERM (both after writing run.json with the steps done).");
  command->callback([request] { run(*request); });
}

namespace {
const SubcommandRegistration kRunRegistration("run", &addRunCommand);
}  // namespace

}  // namespace igmpc::cli
