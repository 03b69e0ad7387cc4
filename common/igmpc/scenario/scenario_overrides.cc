#include "igmpc/scenario/scenario_overrides.h"

#include <charconv>
#include <limits>
#include <string>
#include <vector>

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
