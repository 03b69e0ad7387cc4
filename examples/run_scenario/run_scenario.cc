// SPDX-License-Identifier: Apache-2.0
// Loads a scenario file (by default the paper's geolocation mission shipped with igmpc), flies
// its mission in this process for STEPS steps (default 10) and writes run.json. Exits 0 if every
// step was planned and recorded and no hard constraint was broken, 1 otherwise, 2 on a bad
// scenario.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <variant>

#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/mission/splam_mission.h"
#include "igmpc/scenario/run_record_io.h"
#include "igmpc/scenario/scenario.h"

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : IGMPC_EXAMPLE_SCENARIO;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 10;
  igmpc::MissionRecord record;
  try {
    const igmpc::Scenario scenario = igmpc::loadScenario(path);
    if (const auto* geolocation = std::get_if<igmpc::GeolocationMissionConfig>(&scenario.mission)) {
      igmpc::GeolocationMissionConfig config = *geolocation;
      config.steps = steps;
      record = igmpc::runGeolocationMission(config);
    } else {
      igmpc::SplamMissionConfig config = std::get<igmpc::SplamMissionConfig>(scenario.mission);
      config.steps = steps;
      record = igmpc::runSplamMission(config);
    }
  } catch (const igmpc::ScenarioError& error) {
    std::fprintf(stderr, "%s\n", error.what());
    return 2;
  }
  igmpc::writeRunRecord(record, "run.json");
  std::printf("%s: %s mission, %d steps, %s %.6g -> %.6g, %d constraint violations\n",
              path.c_str(), record.mission.c_str(), record.steps,
              record.final_objective_name.c_str(), record.objective_values.front(),
              record.final_objective_value, record.constraint_violations);
  const bool ok = record.steps == steps &&
                  static_cast<int>(record.objective_values.size()) == steps + 1 &&
                  static_cast<int>(record.planning_seconds.size()) == steps &&
                  record.constraint_violations == 0;
  return ok ? 0 : 1;
}
