// SPDX-License-Identifier: Apache-2.0
#include "igmpc/planning/planner_settings.h"

#include "igmpc/core/error.h"

namespace igmpc {

std::string strategyName(Strategy strategy) {
  switch (strategy) {
    case Strategy::kMpc:
      return "mpc";
    case Strategy::kGreedy:
      return "greedy";
    case Strategy::kFixed:
      return "fixed";
    case Strategy::kRandom:
      return "random";
  }
  return "unknown";
}

Strategy parseStrategy(const std::string& text) {
  for (Strategy s : {Strategy::kMpc, Strategy::kGreedy, Strategy::kFixed, Strategy::kRandom}) {
    if (strategyName(s) == text) return s;
  }
  throw InvalidArgument("unknown strategy '" + text + "': expected mpc, greedy, fixed or random");
}

std::string teamSearchName(TeamSearch team_search) {
  switch (team_search) {
    case TeamSearch::kExact:
      return "exact";
    case TeamSearch::kCoordinateDescent:
      return "coordinate_descent";
    case TeamSearch::kAuto:
      return "auto";
  }
  return "unknown";
}

TeamSearch parseTeamSearch(const std::string& text) {
  for (TeamSearch t : {TeamSearch::kExact, TeamSearch::kCoordinateDescent, TeamSearch::kAuto}) {
    if (teamSearchName(t) == text) return t;
  }
  throw InvalidArgument("unknown team search '" + text +
                        "': expected exact, coordinate_descent or auto");
}

std::string PlannerSettings::validate() const {
  if (horizon < 1 || horizon > 12)
    return "horizon: must be in [1, 12], got " + std::to_string(horizon);
  if (max_doublings < 0 || max_doublings > 8) {
    return "max_doublings: must be in [0, 8], got " + std::to_string(max_doublings);
  }
  if (!(deadline_seconds > 0.0)) return "deadline_seconds: must be > 0";
  if (threads < 1 || threads > 256) {
    return "threads: must be in [1, 256], got " + std::to_string(threads);
  }
  if (long_term_reward.enabled &&
      !(long_term_reward.discount > 0.0 && long_term_reward.discount < 1.0)) {
    return "long_term_reward.discount: must be in (0, 1), got " +
           std::to_string(long_term_reward.discount);
  }
  return {};
}

}  // namespace igmpc
