// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdexcept>
#include <string>
#include <variant>

#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/mission/splam_mission.h"

namespace igmpc {

/// A scenario file could not be read, parsed or validated. The message is one line a person can
/// act on: "FILE:LINE:COLUMN: <parser message>" for syntax errors (1-based line and column),
/// "FILE: cannot open: <reason>" when the file cannot be read, and
/// "FILE: <field.path>: <what was expected>, got <value>" for semantic errors, for example
/// "scenarios/x.textproto: geolocation.robots[1].bank_limit_deg: must be in (0, 90), got 120".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A loaded, validated scenario: exactly one mission, with every angle in radians.
struct Scenario {
  std::string source;  ///< Path or name it was read from.
  std::variant<GeolocationMissionConfig, SplamMissionConfig> mission;  ///< The one mission.
};

/// Reads and validates a Protobuf text-format scenario file (schema: scenario.proto, described in
/// docs/scenarios.md). Unknown fields, non-finite numbers and out-of-range values are errors; the
/// first error found is thrown as ScenarioError and nothing is returned.
Scenario loadScenario(const std::string& path);

/// Parses and validates scenario text; `source` names it in error messages.
Scenario parseScenario(const std::string& text, const std::string& source);

/// The scenario's name (the `name` field of the file).
const std::string& scenarioName(const Scenario& scenario);

/// "geolocation" or "splam".
std::string missionKind(const Scenario& scenario);

/// The planner settings of the scenario's mission.
const PlannerSettings& plannerSettings(const Scenario& scenario);

}  // namespace igmpc
