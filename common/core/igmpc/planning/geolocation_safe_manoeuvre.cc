// SPDX-License-Identifier: Apache-2.0
// GeolocationPrediction::safeManoeuvre: the shortest safe manoeuvre of one UAV, the fallback of a
// UAV with no plan (docs/models.md, "Plans that can always go on").
#include <climits>
#include <cmath>

#include "igmpc/core/angles.h"
#include "igmpc/planning/geolocation_prediction.h"

namespace igmpc {
namespace {

/// Upper bound on the steps a manoeuvre phase may take: keeps the search finite for any input.
constexpr int kMaxPhaseSteps = 20000;

int stepsFor(double amount) {
  return std::isfinite(amount)
             ? static_cast<int>(std::min<double>(std::ceil(amount), kMaxPhaseSteps))
             : kMaxPhaseSteps;
}

}  // namespace

std::optional<std::vector<double>> GeolocationPrediction::safeManoeuvre(int uav, int steps) const {
  const UavModel& model = uavs_[uav].model;
  const UavParameters& parameters = model.parameters();
  const double bank = parameters.bank_limit;
  const double rate = parameters.roll_rate_limit;
  if (!(bank > 0.0) || !(rate > 0.0)) return std::nullopt;
  const WorkingArea& area = safe_region_.area();
  const UavPose& start = root_.poses[uav];
  const double step_length = parameters.speed * step_seconds_;
  const double radius = loiterRadius(uav);
  // A UAV outside the area flies back the shortest way; it may not stray farther out than a turn
  // back costs.
  const double far_limit =
      area.distanceOutside({start.x, start.y}) + 2.0 * radius + 2.0 * step_length;
  const int roll_steps = stepsFor(2.0 * bank / rate) + 1;
  const int max_turn =
      stepsFor(2.0 * kPi / (std::abs(model.turnRate(bank)) * step_seconds_)) + roll_steps;
  const int max_level =
      stepsFor(((area.max_corner - area.min_corner).norm() + far_limit) / step_length) + roll_steps;

  struct Flight {
    UavPose pose;
    Eigen::Vector2d direction;
    bool returning = false;  ///< Outside the area and not yet back in.
    bool alive = true;
  };
  const Arc level = makeArc(model, 0.0);
  const std::array<Arc, 2> banked = {makeArc(model, bank), makeArc(model, -bank)};
  Arc scratch;
  auto fly = [&](Flight* flight, double target) {
    const double roll = model.rollTowards(flight->pose.roll, target);
    const Arc& arc = roll == 0.0     ? level
                     : roll == bank  ? banked[0]
                     : roll == -bank ? banked[1]
                                     : (scratch = makeArc(model, roll));
    if (!flyStep(uav, arc, &flight->pose, &flight->direction, flight->returning)) return false;
    const Eigen::Vector2d position(flight->pose.x, flight->pose.y);
    if (flight->returning && area.contains(position)) flight->returning = false;
    return !flight->returning || area.distanceOutside(position) <= far_limit;
  };

  // The family: turn towards side s for k steps, roll towards level for m steps, loiter. Fewest
  // steps to the loiter first, then fewest turning steps, left before right.
  int best_total = INT_MAX, best_turns = 0, best_side = 0;
  double best_loiter = 0.0;
  Flight initial{start, root_.heading_directions[uav], !area.contains({start.x, start.y})};
  std::array<Flight, 2> turning = {initial, initial};
  for (int k = 0; k <= max_turn && k < best_total; ++k) {
    for (int side = 0; side < (k == 0 ? 1 : 2); ++side) {
      Flight& turn = turning[side];
      if (k > 0 && turn.alive) turn.alive = fly(&turn, side == 0 ? bank : -bank);
      if (!turn.alive) continue;
      Flight straight = turn;
      for (int m = 0; m <= max_level && k + m < best_total; ++m) {
        if (!straight.returning) {
          if (const std::optional<double> loiter =
                  loiterRoll(uav, straight.pose, straight.direction)) {
            best_total = k + m, best_turns = k, best_side = side, best_loiter = *loiter;
            break;
          }
        }
        if (!fly(&straight, 0.0)) break;
      }
    }
  }
  if (best_total == INT_MAX) return std::nullopt;
  std::vector<double> rolls;
  double roll = start.roll;
  for (int t = 0; t < steps; ++t) {
    const double target = t < best_turns   ? (best_side == 0 ? bank : -bank)
                          : t < best_total ? 0.0
                                           : best_loiter;
    roll = model.rollTowards(roll, target);
    rolls.push_back(roll);
  }
  return rolls;
}

}  // namespace igmpc
