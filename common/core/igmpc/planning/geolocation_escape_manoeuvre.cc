// SPDX-License-Identifier: Apache-2.0
// GeolocationPrediction::escapeManoeuvre: the fallback of a UAV that a zone moved or appeared
// over, when no safe manoeuvre exists (docs/models.md, "Plans that can always go on").
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "igmpc/planning/geolocation_prediction.h"

namespace igmpc {

std::optional<std::vector<double>> GeolocationPrediction::escapeManoeuvre(
    int uav, int steps, EscapeBudget* budget) const {
  return escapeFrom(uav, root_.poses[uav], root_.heading_directions[uav], {}, steps, budget);
}

std::optional<std::vector<double>> GeolocationPrediction::escapeAfter(int uav, double roll,
                                                                      int steps,
                                                                      EscapeBudget* budget) const {
  const UavModel& model = uavs_[uav].model;
  if (!model.admissible(root_.poses[uav], roll)) return std::nullopt;
  const UavPose next = model.propagate(root_.poses[uav], roll, step_seconds_);
  return escapeFrom(uav, next, Eigen::Vector2d(std::cos(next.heading), std::sin(next.heading)),
                    {roll}, steps, budget);
}

std::optional<std::vector<double>> GeolocationPrediction::escapeFrom(
    int uav, const UavPose& start, const Eigen::Vector2d& start_direction,
    std::vector<double> rolls, int steps, EscapeBudget* budget) const {
  EscapeBudget own_budget;
  EscapeBudget& spend = budget != nullptr ? *budget : own_budget;
  // Steps flown between two looks at the clock.
  constexpr int kStepsPerClockCheck = 64;
  auto spent = [&] {
    if (spend.steps <= 0) return true;
    if (--spend.steps % kStepsPerClockCheck == 0 && spend.deadline.passed()) spend.steps = 0;
    return spend.steps <= 0;
  };
  const UavModel& model = uavs_[uav].model;
  const UavParameters& parameters = model.parameters();
  const double bank = parameters.bank_limit;
  if (!(bank > 0.0) || !(parameters.roll_rate_limit > 0.0)) return std::nullopt;
  if (!safe_region_.area().contains({start.x, start.y})) return std::nullopt;  // safeManoeuvre's

  // What each step rolls towards: level first, then half and full bank, left before right.
  const std::array<double, 5> targets = {0.0, 0.5 * bank, -0.5 * bank, bank, -bank};
  const std::size_t prefix = rolls.size();
  std::optional<double> loiter;
  // Depth-first to exactly `left` more steps (the shallower ends failed in earlier rounds).
  std::function<bool(const UavPose&, const Eigen::Vector2d&, int)> search =
      [&](const UavPose& pose, const Eigen::Vector2d& direction, int left) {
        if (left == 0) return (loiter = loiterRoll(uav, pose, direction)).has_value();
        std::array<double, targets.size()> tried;
        std::size_t tried_count = 0;
        for (double target : targets) {
          const double roll = model.rollTowards(pose.roll, target);
          if (std::find(tried.begin(), tried.begin() + tried_count, roll) !=
              tried.begin() + tried_count) {
            continue;
          }
          tried[tried_count++] = roll;
          if (spent()) return false;
          UavPose next = pose;
          Eigen::Vector2d next_direction = direction;
          Arc scratch;
          if (!flyStep(uav, arcFor(uav, roll, &scratch), &next, &next_direction, false,
                       InsideZoneRule::kNoDeeperAtEnd)) {
            continue;
          }
          rolls.push_back(roll);
          if (search(next, next_direction, left - 1)) return true;
          rolls.pop_back();
        }
        return false;
      };
  bool found = false;
  for (int depth = 0; depth <= kEscapeDepth && !found && spend.steps > 0; ++depth) {
    rolls.resize(prefix);
    found = search(start, start_direction, depth);
  }
  if (!found) return std::nullopt;
  double roll = rolls.empty() ? start.roll : rolls.back();
  while (static_cast<int>(rolls.size()) < steps) {
    roll = model.rollTowards(roll, *loiter);
    rolls.push_back(roll);
  }
  return rolls;
}

}  // namespace igmpc
