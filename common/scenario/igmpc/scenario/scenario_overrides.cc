// SPDX-License-Identifier: Apache-2.0
#include "igmpc/scenario/scenario_overrides.h"

#include <charconv>
#include <limits>
#include <string>
#include <vector>

#include "igmpc/core/error.h"

namespace igmpc {
namespace {

/// Keeps the first `count` options; the scenario's order is its tie-break order.
void keepFirst(std::vector<double>* options, int count, const std::string& owner,
               const std::string& source) {
  const int available = static_cast<int>(options->size());
  if (count < 1 || count > available) {
    throw ScenarioError(source + ": --options: must be in [1, " + std::to_string(available) +
                        "] (the options of " + owner + "), got " + std::to_string(count));
  }
  options->resize(count);
}

void applyPlanner(PlannerSettings* settings, const ScenarioOverrides& overrides, bool refinable,
                  const std::string& source) {
  if (overrides.strategy) settings->strategy = *overrides.strategy;
  if (overrides.horizon) {
    if (*overrides.horizon < 1 || *overrides.horizon > 12) {
      throw ScenarioError(source + ": --horizon: must be in [1, 12], got " +
                          std::to_string(*overrides.horizon));
    }
    settings->horizon = *overrides.horizon;
  }
  if (overrides.max_doublings) {
    if (*overrides.max_doublings < 0 || *overrides.max_doublings > 8) {
      throw ScenarioError(source + ": --max-doublings: must be in [0, 8], got " +
                          std::to_string(*overrides.max_doublings));
    }
    settings->max_doublings = *overrides.max_doublings;
  }
  if (overrides.refine) {
    if (*overrides.refine && !refinable) {
      throw ScenarioError(source +
                          ": --refine: must be none (only geolocation plans can be refined), got "
                          "ipopt");
    }
    settings->refine = *overrides.refine;
  }
}

}  // namespace

std::string overridesText(const ScenarioOverrides& overrides) {
  std::string text;
  auto add = [&](const char* name, const std::string& value) {
    text.append(name).append("=").append(value).append("\n");
  };
  if (overrides.strategy) add("strategy", strategyName(*overrides.strategy));
  if (overrides.horizon) add("horizon", std::to_string(*overrides.horizon));
  if (overrides.max_doublings) add("max_doublings", std::to_string(*overrides.max_doublings));
  if (overrides.options) add("options", std::to_string(*overrides.options));
  if (overrides.refine) add("refine", *overrides.refine ? "ipopt" : "none");
  if (overrides.steps) add("steps", std::to_string(*overrides.steps));
  if (overrides.seed) add("seed", std::to_string(*overrides.seed));
  return text;
}

ScenarioOverrides parseOverridesText(const std::string& text) {
  ScenarioOverrides overrides;
  std::size_t begin = 0;
  for (int line = 1; begin < text.size(); ++line) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string entry = text.substr(begin, end - begin);
    begin = end + 1;
    const std::size_t equals = entry.find('=');
    const std::string name = entry.substr(0, equals);
    const std::string value = equals == std::string::npos ? "" : entry.substr(equals + 1);
    auto number = [&]() -> std::int64_t {
      std::int64_t parsed = 0;
      const auto [rest, error] = std::from_chars(value.data(), value.data() + value.size(), parsed);
      if (error != std::errc() || rest != value.data() + value.size() || value.empty()) {
        throw ScenarioError("overrides:" + std::to_string(line) + ": " + name +
                            ": expected a whole number, got '" + value + "'");
      }
      return parsed;
    };
    try {
      if (name == "strategy") {
        overrides.strategy = parseStrategy(value);
      } else if (name == "horizon") {
        overrides.horizon = static_cast<int>(number());
      } else if (name == "max_doublings") {
        overrides.max_doublings = static_cast<int>(number());
      } else if (name == "options") {
        overrides.options = static_cast<int>(number());
      } else if (name == "refine" && (value == "ipopt" || value == "none")) {
        overrides.refine = value == "ipopt";
      } else if (name == "steps") {
        overrides.steps = static_cast<int>(number());
      } else if (name == "seed") {
        std::uint64_t seed = 0;
        const auto [rest, error] = std::from_chars(value.data(), value.data() + value.size(), seed);
        if (error != std::errc() || rest != value.data() + value.size() || value.empty()) {
          throw ScenarioError("overrides:" + std::to_string(line) +
                              ": seed: expected a seed, got '" + value + "'");
        }
        overrides.seed = seed;
      } else {
        throw ScenarioError("overrides:" + std::to_string(line) + ": unknown override '" + entry +
                            "'");
      }
    } catch (const InvalidArgument& error) {
      throw ScenarioError("overrides:" + std::to_string(line) + ": " + error.what());
    }
  }
  return overrides;
}

Scenario applyOverrides(const Scenario& scenario, const ScenarioOverrides& overrides) {
  Scenario result = scenario;
  const std::string& source = scenario.source;
  if (overrides.steps && *overrides.steps < 1) {
    throw ScenarioError(source + ": --steps: must be >= 1, got " +
                        std::to_string(*overrides.steps));
  }
  if (auto* mission = std::get_if<GeolocationMissionConfig>(&result.mission)) {
    applyPlanner(&mission->planner, overrides, /*refinable=*/true, source);
    if (overrides.options) {
      for (std::size_t i = 0; i < mission->uavs.size(); ++i) {
        keepFirst(&mission->uavs[i].roll_options, *overrides.options,
                  "geolocation.robots[" + std::to_string(i) + "]", source);
      }
    }
    if (overrides.steps) mission->steps = *overrides.steps;
    if (overrides.seed) mission->seed = *overrides.seed;
  } else {
    auto& splam = std::get<SplamMissionConfig>(result.mission);
    applyPlanner(&splam.planner, overrides, /*refinable=*/false, source);
    if (overrides.options) {
      keepFirst(&splam.turn_rate_options, *overrides.options, "splam.robot", source);
    }
    if (overrides.steps) splam.steps = *overrides.steps;
    if (overrides.seed) splam.seed = *overrides.seed;
  }
  return result;
}

std::string checkSeedFlag(std::string& text) {
  const bool digits_only =
      !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (!digits_only || error != std::errc() || end != text.data() + text.size()) {
    return "must be a whole number in [0, " +
           std::to_string(std::numeric_limits<std::uint64_t>::max()) + "], got " + text;
  }
  text = std::to_string(value);
  return "";
}

}  // namespace igmpc
