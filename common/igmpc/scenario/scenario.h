#pragma once

#include <stdexcept>
#include <string>
#include <variant>

#include "igmpc/mission/geolocation_mission.h"
#include "igmpc/mission/splam_mission.h"

namespace igmpc {

/// A scenario file could not be read, parsed or validated. The message is one line a person can
/// act on: "FILE:LINE:COLUMN: <parser message>" for syntax errors, and
/// "FILE: <field.path>: <what was expected>, got <value>" for semantic errors, for example
/// "scenarios/x.textproto: robots[1].bank_limit_deg: must be in (0, 90), got 120".
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A loaded, validated scenario: exactly one mission.
struct Scenario {
  std::string source;  ///< Path or name it was read from.
  std::variant<GeolocationMissionConfig, SplamMissionConfig> mission;
};

/// Reads and validates a Protobuf text-format scenario file (schema: scenario.proto).
/// Throws ScenarioError.
Scenario loadScenario(const std::string& path);

/// Parses and validates scenario text; `source` names it in error messages.
Scenario parseScenario(const std::string& text, const std::string& source);

}  // namespace igmpc
