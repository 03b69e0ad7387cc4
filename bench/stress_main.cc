// SPDX-License-Identifier: Apache-2.0
// igmpc_stress: flies thousands of random geolocation scenarios with every strategy and checks
// each run with the independent checker of tests/checker (kinematics, working area, no-go zones
// rebuilt from a replay of the information filter, field of view). Writes stress.csv (one row a
// run), stress.md (the totals) and, for every run the checker does not pass, the scenario, its
// run.json and the checker's findings under failures/. Exit status 0 when every run is clean
// (and, with --deadline, every step planned within the deadline plus --late-tolerance-ms).

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "geolocation_run_checker.h"
#include "igmpc/logging.h"
#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/refine/ipopt_geolocation_refiner.h"
#include "igmpc/report/text_file.h"
#include "igmpc/scenario/run_record_io.h"
#include "igmpc/scenario/scenario.h"
#include "mission_spec.h"
#include "stress_scenarios.h"

namespace {

struct Options {
  int runs = 2000;
  int steps = 100;
  std::uint64_t seed = 1;
  int threads = 2;
  double deadline_seconds = 0.0;
  double late_tolerance_ms = 10.0;
  bool refine = false;
  int only = -1;
  std::string out = "runs/stress";
};

struct Row {
  int index = 0;
  igmpc::bench::StressScenario scenario;
  igmpc::check::Verdict verdict;
  double final_objective = 0.0;
  int late_steps = 0;
  double max_late_ms = 0.0;
  double seconds = 0.0;
  std::string error;  ///< The mission or the checker threw.

  bool clean(const Options& options) const {
    return error.empty() && verdict.clean() && (options.deadline_seconds <= 0.0 || late_steps == 0);
  }
};

Row flyOne(const Options& options, int index, std::mutex& refine_mutex) {
  Row row;
  row.index = index;
  const auto started = std::chrono::steady_clock::now();
  row.scenario = igmpc::bench::stressScenario(options.seed, index, options.steps,
                                              options.deadline_seconds, options.refine);
  std::string json;
  try {
    const igmpc::Scenario scenario =
        igmpc::parseScenario(row.scenario.text, "stress-" + std::to_string(index));
    const auto& config = std::get<igmpc::GeolocationMissionConfig>(scenario.mission);
    igmpc::MissionRecord record;
    if (options.refine) {
      std::lock_guard<std::mutex> lock(refine_mutex);  // Ipopt is not thread-safe
      igmpc::IpoptGeolocationRefiner refiner;
      record = igmpc::runGeolocationMission(config, &refiner);
    } else {
      record = igmpc::runGeolocationMission(config);
    }
    row.final_objective = record.final_objective_value;
    if (options.deadline_seconds > 0.0) {
      for (double seconds : record.planning_seconds) {
        const double late_ms = 1e3 * (seconds - options.deadline_seconds);
        row.max_late_ms = std::max(row.max_late_ms, late_ms);
        if (late_ms > options.late_tolerance_ms) ++row.late_steps;
      }
    }
    json = igmpc::runRecordToJson(record);
    row.verdict = igmpc::check::checkGeolocationRun(nlohmann::json::parse(json),
                                                    igmpc::check::missionSpecOf(config));
  } catch (const std::exception& error) {
    row.error = error.what();
  }
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (!row.clean(options)) {
    const std::filesystem::path failures = std::filesystem::path(options.out) / "failures";
    std::filesystem::create_directories(failures);
    const std::string stem = "run-" + std::to_string(index);
    igmpc::writeTextFile((failures / (stem + ".textproto")).string(), row.scenario.text);
    if (!json.empty()) igmpc::writeTextFile((failures / (stem + ".run.json")).string(), json);
    igmpc::writeTextFile((failures / (stem + ".txt")).string(),
                         row.error.empty() ? row.verdict.summary() + "\n" : row.error + "\n");
  }
  return row;
}

std::string csvOf(const std::vector<Row>& rows) {
  std::string text =
      "index,label,uavs,targets,bank_limit_deg,start_inside_zone,steps,kinematic_errors,"
      "limit_errors,area_exits,area_exits_avoidable,area_exits_estimate_jump,area_steps_outside,"
      "area_steps_returning,zone_avoidable,"
      "zone_trapped,zone_start_inside,zone_estimate_jump,deepest_zone_entry_m,"
      "field_of_view_errors,estimate_mismatches,final_objective,late_steps,max_late_ms,seconds,"
      "error\n";
  char line[1024];
  for (const Row& row : rows) {
    const igmpc::check::Verdict& v = row.verdict;
    std::snprintf(
        line, sizeof(line),
        "%d,%s,%d,%d,%.2f,%d,%d,%d,%d,%d,%d,%d,%d,%d,%d,%d,%d,%d,%.4g,%d,%d,%.6g,%d,%.3f,%.3f,",
        row.index, row.scenario.label.c_str(), row.scenario.uavs, row.scenario.targets,
        row.scenario.bank_limit_deg, row.scenario.start_inside_zone ? 1 : 0, v.steps,
        v.kinematic_errors, v.limit_errors, v.area_exits, v.avoidableAreaExits(),
        v.area_exits_by_cause[2], v.area_steps_outside, v.area_steps_returning, v.zone_steps[0],
        v.zone_steps[3], v.zone_steps[1], v.zone_steps[2], v.deepest_zone_entry,
        v.field_of_view_errors, v.estimate_mismatches, row.final_objective, row.late_steps,
        row.max_late_ms, row.seconds);
    text += line;
    std::string error = row.error;
    for (char& c : error) {
      if (c == ',' || c == '\n' || c == '"') c = ' ';
    }
    text += error + "\n";
  }
  return text;
}

/// Totals per strategy label and overall, as a Markdown table.
std::string summaryOf(const std::vector<Row>& rows, const Options& options) {
  struct Totals {
    int runs = 0, clean = 0, uav_steps = 0, kinematic = 0, limits = 0, area_exits = 0,
        area_exits_avoidable = 0, area_outside = 0, not_returning = 0, avoidable = 0, trapped = 0,
        start_inside = 0, jumps = 0, fov = 0, estimates = 0, late = 0, errors = 0;
    double deepest = 0.0, max_late_ms = 0.0;
  };
  std::map<std::string, Totals> by_label;
  auto add = [&](Totals& t, const Row& row) {
    const igmpc::check::Verdict& v = row.verdict;
    ++t.runs;
    t.clean += row.clean(options) ? 1 : 0;
    t.uav_steps += v.steps * v.robots;
    t.kinematic += v.kinematic_errors;
    t.limits += v.limit_errors;
    t.area_exits += v.area_exits;
    t.area_exits_avoidable += v.avoidableAreaExits();
    t.area_outside += v.area_steps_outside;
    t.not_returning += v.area_steps_outside - v.area_exits - v.area_steps_returning;
    t.avoidable += v.zone_steps[0];
    t.trapped += v.zone_steps[3];
    t.start_inside += v.zone_steps[1];
    t.jumps += v.zone_steps[2];
    t.fov += v.field_of_view_errors;
    t.estimates += v.estimate_mismatches;
    t.late += row.late_steps;
    t.errors += row.error.empty() ? 0 : 1;
    t.deepest = std::max(t.deepest, v.deepest_zone_entry);
    t.max_late_ms = std::max(t.max_late_ms, row.max_late_ms);
  };
  Totals all;
  for (const Row& row : rows) {
    add(by_label[row.scenario.label], row);
    add(all, row);
  }
  std::string text = "# Planner stress run\n\n";
  char line[1024];
  std::snprintf(
      line, sizeof(line),
      "%d runs of %d steps, seed %llu%s%s. Counts are UAV-steps (a step of one UAV). "
      "Zone steps by cause: avoidable (some admissible roll kept clear), trapped (no "
      "roll could, and no zone had moved: an earlier choice), start inside (inside "
      "since step 0, or no roll of step 0 kept clear), estimate jump (no roll could, "
      "after a zone moved). Area exits are judged the same way (avoidable: some roll kept "
      "inside and clear of every zone); steps outside after an exit must fly a return "
      "(heading into the area, or turning as hard as the limits allow).\n\n",
      all.runs, options.steps, static_cast<unsigned long long>(options.seed),
      options.deadline_seconds > 0.0 ? ", with a deadline" : "",
      options.refine ? ", Ipopt refinement" : "");
  text += line;
  if (options.deadline_seconds > 0.0) {
    std::snprintf(line, sizeof(line), "Deadline %.3f s; a step is late past %.1f ms over it.\n\n",
                  options.deadline_seconds, options.late_tolerance_ms);
    text += line;
  }
  text +=
      "| strategy | runs | clean | UAV-steps | kinematic | limits | area exits | avoidable "
      "| steps outside | not returning | zone: avoidable | trapped | start inside | estimate jump "
      "| deepest [m] | field of view "
      "| estimate mismatches | late steps | max late [ms] | errors |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto rowOf = [&](const std::string& label, const Totals& t) {
    std::snprintf(
        line, sizeof(line),
        "| %s | %d | %d | %d | %d | %d | %d | %d | %d | %d | %d | %d | %d | %d | %.3g | %d | %d "
        "| %d | %.1f | %d |\n",
        label.c_str(), t.runs, t.clean, t.uav_steps, t.kinematic, t.limits, t.area_exits,
        t.area_exits_avoidable, t.area_outside, t.not_returning, t.avoidable, t.trapped,
        t.start_inside, t.jumps, t.deepest, t.fov, t.estimates, t.late, t.max_late_ms, t.errors);
    text += line;
  };
  for (const auto& [label, totals] : by_label) rowOf(label, totals);
  rowOf("**all**", all);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "igmpc_stress: flies random geolocation scenarios with every strategy and checks every run "
      "with an independent checker (kinematics, working area, no-go zones rebuilt from a replay "
      "of the information filter, field of view). Exit 0 when every run is clean."};
  Options options;
  app.add_option("--runs", options.runs, "Scenarios to fly")->check(CLI::Range(1, 1000000));
  app.add_option("--steps", options.steps, "Steps of each mission")->check(CLI::Range(1, 100000));
  app.add_option("--seed", options.seed, "Seed of the scenario generator");
  app.add_option("--threads", options.threads, "Missions flown at once (1 with --refine)")
      ->check(CLI::Range(1, 64));
  app.add_option("--deadline", options.deadline_seconds,
                 "Planning deadline per step [s]; 0: none. Steps later than it count as late")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--late-tolerance-ms", options.late_tolerance_ms,
                 "How far past the deadline a step may end before it counts as late [ms]")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--refine", options.refine, "Refine mpc plans with Ipopt");
  app.add_option("--only", options.only, "Fly only scenario INDEX (to reproduce a failure)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--out", options.out, "Directory for stress.csv, stress.md and failures/");
  CLI11_PARSE(app, argc, argv);
  if (options.refine) options.threads = 1;

  std::filesystem::create_directories(options.out);
  // failures/ holds this run's findings only: an earlier run's would read as this one's.
  const std::filesystem::path old_failures = std::filesystem::path(options.out) / "failures";
  if (const auto removed = std::filesystem::remove_all(old_failures); removed > 0) {
    igmpc::log()->info("stress: removed {} files of an earlier run from {}", removed - 1,
                       old_failures.string());
  }
  std::vector<int> indices;
  if (options.only >= 0) {
    indices.push_back(options.only);
  } else {
    for (int i = 0; i < options.runs; ++i) indices.push_back(i);
  }
  std::vector<Row> rows(indices.size());
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0}, unclean{0};
  std::mutex refine_mutex;
  const auto started = std::chrono::steady_clock::now();
  auto work = [&] {
    for (std::size_t k = next++; k < indices.size(); k = next++) {
      rows[k] = flyOne(options, indices[k], refine_mutex);
      if (!rows[k].clean(options)) {
        ++unclean;
        igmpc::log()->warn("stress: run {} ({}) not clean: {}", rows[k].index,
                           rows[k].scenario.label,
                           rows[k].error.empty() ? rows[k].verdict.summary() : rows[k].error);
      }
      const int finished = ++done;
      if (finished % std::max<int>(1, static_cast<int>(indices.size()) / 20) == 0 ||
          finished == static_cast<int>(indices.size())) {
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        igmpc::log()->info("stress: {} of {} runs, {} not clean, {:.0f} s", finished,
                           indices.size(), unclean.load(), elapsed);
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < options.threads; ++t) threads.emplace_back(work);
  work();
  for (std::thread& thread : threads) thread.join();

  const std::filesystem::path out(options.out);
  igmpc::writeTextFile((out / "stress.csv").string(), csvOf(rows));
  const std::string summary = summaryOf(rows, options);
  igmpc::writeTextFile((out / "stress.md").string(), summary);
  std::fputs(summary.c_str(), stdout);
  return unclean.load() == 0 ? 0 : 1;
}
