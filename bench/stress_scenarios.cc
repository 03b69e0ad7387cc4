// SPDX-License-Identifier: Apache-2.0
#include "stress_scenarios.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include "igmpc/scenario/scenario.h"

namespace igmpc::bench {
namespace {

constexpr double kGravity = 9.80665;
constexpr double kDegrees = 3.14159265358979323846 / 180.0;
/// Draws of one scenario index before the generator gives up (no safe start found).
constexpr int kMaxAttempts = 10000;

struct DrawnUav {
  double speed, bank_deg, rate_deg;  // rate_deg <= 0: no limit
  double altitude, half_fov_deg, noise_deg;
  std::vector<double> options_deg;
  double fixed_deg;
  double x = 0, y = 0, heading_deg = 0;
  double turnRadius() const { return speed * speed / (kGravity * std::tan(bank_deg * kDegrees)); }
  /// Steps to roll from level to the bank limit, and the ground they cover.
  double rollInDistance(double step_seconds) const {
    const double steps = rate_deg > 0.0 ? std::ceil(bank_deg / rate_deg) : 1.0;
    return (steps + 1.0) * speed * step_seconds;
  }
};

struct DrawnTarget {
  double x, y, z;
  bool known;
  double prior_h, prior_v;
};

/// True if the UAV, rolling from its start towards the bank limit of one side at its roll-rate
/// limit and then circling there, stays in the area and clear of every zone of the scenario's
/// step-0 belief (`region`) by 1 m (the safe manoeuvre every start must have, so that a UAV can
/// always keep clear). The roll-in is flown with the model and sampled at 32 points a step; the
/// circle is judged in closed form.
bool hasSafeLoiter(const GeolocationMissionConfig& config, const SafeRegion& region,
                   std::size_t uav) {
  constexpr double kMargin = 1.0;
  constexpr int kSamples = 32;
  const GeolocationUavConfig& drawn = config.uavs[uav];
  const UavModel model(drawn.model);
  const double bank = drawn.model.bank_limit;
  const double rate = drawn.model.roll_rate_limit;
  const double radius = drawn.model.speed * drawn.model.speed / (kGravity * std::tan(bank));
  auto clear = [&](const Eigen::Vector2d& point) {
    const WorkingArea& area = region.area();
    if (!((point.array() - kMargin >= area.min_corner.array()).all() &&
          (point.array() + kMargin <= area.max_corner.array()).all())) {
      return false;
    }
    return std::none_of(region.zones().begin(), region.zones().end(), [&](const NoGoZone& zone) {
      return (point - zone.centre).norm() < zone.radius + kMargin;
    });
  };
  for (double side : {1.0, -1.0}) {
    UavPose pose = drawn.initial_pose;
    bool ok = clear({pose.x, pose.y});
    for (int step = 0; ok && std::abs(side * bank - pose.roll) > rate + 1e-12; ++step) {
      const double roll = pose.roll + std::copysign(rate, side * bank - pose.roll);
      for (int s = 1; s <= kSamples && ok; ++s) {
        const UavPose sample = model.propagate(pose, roll, config.step_seconds * s / kSamples);
        ok = clear({sample.x, sample.y});
      }
      pose = model.propagate(pose, roll, config.step_seconds);
    }
    if (!ok) continue;
    const Eigen::Vector2d left(-std::sin(pose.heading), std::cos(pose.heading));
    const Eigen::Vector2d centre = Eigen::Vector2d(pose.x, pose.y) + side * radius * left;
    const double reach = radius + kMargin;
    ok = (centre.array() - reach >= region.area().min_corner.array()).all() &&
         (centre.array() + reach <= region.area().max_corner.array()).all();
    for (const NoGoZone& zone : region.zones()) {
      const double distance = (centre - zone.centre).norm();
      ok = ok && (distance >= reach + zone.radius || distance + zone.radius + kMargin <= radius);
    }
    if (ok) return true;
  }
  return false;
}

/// The area and the zones of the scenario's step-0 belief.
SafeRegion initialSafeRegion(const GeolocationMissionConfig& config) {
  return GeolocationPlanner(geolocationPlannerConfig(config))
      .safeRegion(initialGeolocationBelief(config));
}

/// True if the UAV starts inside a zone of `region`.
bool startsInsideZone(const GeolocationMissionConfig& config, const SafeRegion& region,
                      std::size_t uav) {
  const Eigen::Vector2d start(config.uavs[uav].initial_pose.x, config.uavs[uav].initial_pose.y);
  return std::any_of(region.zones().begin(), region.zones().end(),
                     [&](const NoGoZone& zone) { return zone.contains(start); });
}

std::string numberList(const std::vector<double>& values) {
  std::ostringstream text;
  text.precision(10);
  for (std::size_t i = 0; i < values.size(); ++i) text << (i ? ", " : "") << values[i];
  return text.str();
}

}  // namespace

StressScenario stressScenario(std::uint64_t seed, int index, int steps, double deadline_seconds,
                              bool refine) {
  for (int attempt = 0;; ++attempt) {
    std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                           static_cast<std::uint32_t>(index), static_cast<std::uint32_t>(attempt)};
    std::mt19937_64 random(sequence);
    auto uniform = [&](double low, double high) {
      return std::uniform_real_distribution<double>(low, high)(random);
    };
    auto chance = [&](double p) { return uniform(0.0, 1.0) < p; };
    auto integer = [&](int low, int high) {
      return std::uniform_int_distribution<int>(low, high)(random);
    };

    StressScenario result;
    const double step_seconds = uniform(1.0, 2.0);
    result.uavs = integer(1, 3);
    result.targets = integer(1, 6);
    std::vector<DrawnUav> uavs(result.uavs);
    double largest_need = 0.0;
    for (std::size_t i = 0; i < uavs.size(); ++i) {
      DrawnUav& uav = uavs[i];
      uav.speed = uniform(20.0, 40.0);
      uav.bank_deg = uniform(15.0, 45.0);
      uav.rate_deg = chance(0.3) ? 0.0 : uniform(5.0, 60.0);
      uav.altitude = 250.0 + 60.0 * static_cast<double>(i) + uniform(0.0, 40.0);
      uav.half_fov_deg = uniform(10.0, 25.0);
      uav.noise_deg = uniform(0.5, 3.0);
      const double a = uav.bank_deg * uniform(0.4, 1.0);
      if (chance(0.25)) {
        uav.options_deg = {0.0, -a, a, -0.5 * a, 0.5 * a};
      } else if (chance(0.15)) {
        uav.options_deg = {-a, a, 0.3 * a};
      } else {
        uav.options_deg = {0.0, -a, a};
      }
      uav.fixed_deg = chance(0.7) ? uav.options_deg[integer(0, uav.options_deg.size() - 1)]
                                  : uniform(-uav.bank_deg, uav.bank_deg);
      result.bank_limit_deg = std::max(result.bank_limit_deg, uav.bank_deg);
      largest_need =
          std::max(largest_need, 2.0 * uav.turnRadius() + uav.rollInDistance(step_seconds));
    }
    // The area holds a loiter circle of every UAV with room to spare.
    const double width = std::max(uniform(1200.0, 3000.0), 2.5 * largest_need);
    const double height = std::max(uniform(1200.0, 3000.0), 2.5 * largest_need);
    const double min_x = -0.5 * width, min_y = -0.5 * height;
    std::vector<DrawnTarget> targets(result.targets);
    for (DrawnTarget& target : targets) {
      if (chance(0.3)) {  // near the boundary
        const double along = uniform(0.0, 1.0), inset = uniform(10.0, 150.0);
        switch (integer(0, 3)) {
          case 0:
            target.x = min_x + inset, target.y = min_y + along * height;
            break;
          case 1:
            target.x = min_x + width - inset, target.y = min_y + along * height;
            break;
          case 2:
            target.x = min_x + along * width, target.y = min_y + inset;
            break;
          default:
            target.x = min_x + along * width, target.y = min_y + height - inset;
            break;
        }
      } else {
        target.x = uniform(min_x + 50.0, min_x + width - 50.0);
        target.y = uniform(min_y + 50.0, min_y + height - 50.0);
      }
      target.z = uniform(-10.0, 10.0);
      target.known = !chance(0.1);
      target.prior_h = uniform(5.0, 60.0);
      target.prior_v = uniform(3.0, 20.0);
    }
    const double safety = uniform(5.0, 30.0);
    result.start_inside_zone = chance(0.05);
    for (std::size_t i = 0; i < uavs.size(); ++i) {
      DrawnUav& uav = uavs[i];
      const double keep = uav.turnRadius() * 2.0 + uav.rollInDistance(step_seconds);
      uav.heading_deg = uniform(-180.0, 180.0);
      const bool near_zone = chance(0.3);
      const DrawnTarget& target = targets[integer(0, targets.size() - 1)];
      if ((i == 0 && result.start_inside_zone) || near_zone) {
        const double zone = 2.45 * target.prior_h + safety;
        const double distance = (i == 0 && result.start_inside_zone) ? uniform(0.0, 0.5 * zone)
                                                                     : zone + uniform(5.0, 120.0);
        const double bearing = uniform(-3.14159, 3.14159);
        uav.x = target.x + distance * std::cos(bearing);
        uav.y = target.y + distance * std::sin(bearing);
      } else {
        uav.x = uniform(min_x + keep, min_x + width - keep);
        uav.y = uniform(min_y + keep, min_y + height - keep);
      }
      uav.x = std::clamp(uav.x, min_x + keep, min_x + width - keep);
      uav.y = std::clamp(uav.y, min_y + keep, min_y + height - keep);
    }
    // The strategy.
    const double pick = uniform(0.0, 1.0);
    int horizon = 1;
    std::string team_search = "exact";
    if (pick < 0.5) {
      result.strategy = "mpc";
      std::size_t options = 0;
      for (const DrawnUav& uav : uavs) options = std::max(options, uav.options_deg.size());
      horizon = integer(2, 5);
      while (horizon > 2 && std::pow(static_cast<double>(options), horizon * result.uavs) > 1e6) {
        --horizon;
      }
      if (result.uavs > 1 && chance(0.2)) team_search = "coordinate_descent";
    } else if (pick < 0.7) {
      result.strategy = "greedy";
    } else if (pick < 0.85) {
      result.strategy = "fixed";
    } else {
      result.strategy = "random";
    }
    result.label = result.strategy;
    if (result.strategy == "mpc") {
      result.label += (team_search == "exact" ? " N=" : " cd N=") + std::to_string(horizon);
    }
    const int max_doublings = integer(0, 4);
    const std::string measure = chance(0.85) ? "min_eig" : "log_det";

    std::ostringstream text;
    text.precision(10);
    text << "name: \"stress-" << index << "\"\ngeolocation {\n  step_seconds: " << step_seconds
         << "\n  steps: " << steps << "\n  seed: " << (seed * 7919 + index) % 1000003 + 1 << "\n";
    for (std::size_t i = 0; i < uavs.size(); ++i) {
      const DrawnUav& uav = uavs[i];
      text << "  robots {\n    id: " << i << "\n    initial_pose { x: " << uav.x << " y: " << uav.y
           << " heading_deg: " << uav.heading_deg
           << " roll_deg: 0 }\n    altitude: " << uav.altitude << "\n    speed: " << uav.speed
           << "\n    bank_limit_deg: " << uav.bank_deg << "\n";
      if (uav.rate_deg > 0.0) text << "    roll_rate_limit_deg_per_step: " << uav.rate_deg << "\n";
      text << "    camera { half_field_of_view_deg: " << uav.half_fov_deg
           << " bearing_stddev_deg: " << uav.noise_deg << " elevation_stddev_deg: " << uav.noise_deg
           << " }\n    roll_options_deg: [" << numberList(uav.options_deg)
           << "]\n    fixed_roll_deg: " << uav.fixed_deg << "\n  }\n";
    }
    for (std::size_t j = 0; j < targets.size(); ++j) {
      const DrawnTarget& target = targets[j];
      text << "  targets { id: " << j << " x: " << target.x << " y: " << target.y
           << " z: " << target.z << " known_at_start: " << (target.known ? "true" : "false")
           << " prior_stddev_horizontal: " << target.prior_h
           << " prior_stddev_vertical: " << target.prior_v << " }\n";
    }
    text << "  initialisation { ground_height: 0 ground_height_stddev: 10 }\n  safety_distance: "
         << safety << "\n  area { min_x: " << min_x << " min_y: " << min_y
         << " max_x: " << min_x + width << " max_y: " << min_y + height
         << " }\n  arc_samples: 4\n  planner {\n    strategy: \"" << result.strategy
         << "\"\n    horizon: " << horizon << "\n    max_doublings: " << max_doublings
         << "\n    team_search: \"" << team_search << "\"\n    refine: \""
         << (refine && result.strategy == "mpc" ? "ipopt" : "none") << "\"\n";
    if (deadline_seconds > 0.0) text << "    deadline_seconds: " << deadline_seconds << "\n";
    text << "  }\n  objective_schedule { from_step: 0 measure: \"" << measure << "\" }\n}\n";
    result.text = text.str();

    // Keep only starts from which every UAV can keep clear (but the one placed inside a zone).
    const Scenario scenario = parseScenario(result.text, "stress-" + std::to_string(index));
    const auto& config = std::get<GeolocationMissionConfig>(scenario.mission);
    const SafeRegion region = initialSafeRegion(config);
    bool viable = true;
    for (std::size_t i = 0; i < config.uavs.size() && viable; ++i) {
      if (i == 0 && result.start_inside_zone) {
        // Placed inside a zone, unless the clamp into the area moved it out: then it is an
        // ordinary start and must have a safe loiter.
        result.start_inside_zone = startsInsideZone(config, region, i);
        if (result.start_inside_zone) continue;
      }
      viable = hasSafeLoiter(config, region, i);
    }
    if (viable) return result;
    if (attempt >= kMaxAttempts) {
      throw std::runtime_error("stress scenario " + std::to_string(index) + ": no start with a " +
                               "safe loiter in " + std::to_string(kMaxAttempts) + " draws");
    }
  }
}

}  // namespace igmpc::bench
