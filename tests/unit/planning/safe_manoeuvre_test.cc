// SPDX-License-Identifier: Apache-2.0
// The terminal set of every geolocation plan (GeolocationPrediction::loiterRoll) and the safe
// manoeuvre of a UAV with no plan (safeManoeuvre), checked against flights of the model sampled
// far more finely than the planner samples them.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "igmpc/core/angles.h"
#include "igmpc/planning/geolocation_prediction.h"

namespace igmpc {
namespace {

constexpr double kStep = 1.5;
constexpr int kFlightSamples = 64;  // per step, against the planner's 4

UavParameters gentleUav() {
  UavParameters parameters;
  parameters.speed = 30.0;
  parameters.bank_limit = degreesToRadians(20.0);
  parameters.roll_rate_limit = degreesToRadians(15.0);
  return parameters;
}

WorkingArea square(double half) {
  WorkingArea area;
  area.min_corner = Eigen::Vector2d(-half, -half);
  area.max_corner = Eigen::Vector2d(half, half);
  return area;
}

GeolocationPrediction problemAt(const UavPose& pose, std::vector<NoGoZone> zones,
                                const WorkingArea& area) {
  const UavParameters parameters = gentleUav();
  std::vector<PlanningUav> uavs{{UavModel(parameters),
                                 BearingElevationCamera(CameraParameters()),
                                 {0.0, degreesToRadians(-15.0), degreesToRadians(15.0)}}};
  return GeolocationPrediction(uavs, {pose}, GeolocationBelief(),
                               SafeRegion(area, std::move(zones)),
                               Objective(Measure::kTrace, MatrixKind::kInformation), kStep, 4);
}

/// Least clearance [m] (negative: inside a zone or outside the area) of the flight of `rolls`
/// and then `hold` steps more at the last roll, from `pose`, sampled kFlightSamples a step.
double clearance(const UavModel& model, UavPose pose, const std::vector<double>& rolls, int hold,
                 const std::vector<NoGoZone>& zones, const WorkingArea& area) {
  double least = std::numeric_limits<double>::infinity();
  auto look = [&](const UavPose& at) {
    const Eigen::Vector2d point(at.x, at.y);
    least = std::min({least, point.x() - area.min_corner.x(), area.max_corner.x() - point.x(),
                      point.y() - area.min_corner.y(), area.max_corner.y() - point.y()});
    for (const NoGoZone& zone : zones) {
      least = std::min(least, (point - zone.centre).norm() - zone.radius);
    }
  };
  std::vector<double> all = rolls;
  all.insert(all.end(), hold, rolls.back());
  for (double roll : all) {
    for (int s = 1; s <= kFlightSamples; ++s)
      look(model.propagate(pose, roll, kStep * s / kFlightSamples));
    pose = model.propagate(pose, roll, kStep);
  }
  return least;
}

/// The roll-in to `target` from `roll` at the rate limit: the rolls flown until `target` is.
std::vector<double> rollIn(const UavModel& model, double roll, double target) {
  std::vector<double> rolls;
  do {
    roll = model.rollTowards(roll, target);
    rolls.push_back(roll);
  } while (roll != target);
  return rolls;
}

struct RandomCase {
  UavPose pose;
  std::vector<NoGoZone> zones;
};

RandomCase randomCase(std::mt19937_64& random, const WorkingArea& area) {
  std::uniform_real_distribution<double> inside(area.min_corner.x(), area.max_corner.x());
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> radius(20.0, 150.0);
  std::uniform_int_distribution<int> option(0, 2);
  const double options[] = {0.0, degreesToRadians(-15.0), degreesToRadians(15.0)};
  RandomCase result;
  result.pose =
      UavPose{inside(random), inside(random), 400.0, angle(random), options[option(random)]};
  for (int z = 0; z < 3; ++z) {
    NoGoZone zone{TargetId(z), Eigen::Vector2d(inside(random), inside(random)), radius(random)};
    if (!zone.contains({result.pose.x, result.pose.y})) result.zones.push_back(zone);
  }
  return result;
}

TEST(LoiterRoll, IsClearExactlyWhenTheFlownCircleIs) {
  const WorkingArea area = square(700.0);
  const UavModel model(gentleUav());
  const double bank = gentleUav().bank_limit;
  // Steps of a full circle at `roll`, and one more.
  auto fullTurn = [&](double roll) {
    return static_cast<int>(std::ceil(2.0 * kPi / (std::abs(model.turnRate(roll)) * kStep))) + 1;
  };
  std::mt19937_64 random(18);
  int clear = 0, blocked = 0;
  for (int instance = 0; instance < 600; ++instance) {
    const RandomCase c = randomCase(random, area);
    const GeolocationPrediction problem = problemAt(c.pose, c.zones, area);
    const Eigen::Vector2d direction(std::cos(c.pose.heading), std::sin(c.pose.heading));
    const std::optional<double> loiter = problem.loiterRoll(0, c.pose, direction);
    double best = -std::numeric_limits<double>::infinity();
    std::vector<double> circles{bank, -bank};
    if (c.pose.roll != 0.0) circles.push_back(c.pose.roll);  // the circle it is on
    for (double side : circles) {
      const double flown =
          clearance(model, c.pose, rollIn(model, c.pose.roll, side), fullTurn(side), c.zones, area);
      if (loiter && side == *loiter) {
        EXPECT_GE(flown, 0.0) << "instance " << instance;
      }
      best = std::max(best, flown);
    }
    if (loiter) {
      ++clear;
    } else {
      ++blocked;
      // Refused only when no side clears by more than the chords' bulge the planner allows for.
      EXPECT_LT(best, 0.5) << "instance " << instance;
    }
  }
  EXPECT_GT(clear, 100);
  EXPECT_GT(blocked, 100);
}

TEST(LoiterRoll, WhatRemainsAfterAStepOfItIsALoiterAgain) {
  const WorkingArea area = square(700.0);
  const UavModel model(gentleUav());
  std::mt19937_64 random(19);
  int checked = 0;
  for (int instance = 0; instance < 400; ++instance) {
    const RandomCase c = randomCase(random, area);
    const GeolocationPrediction problem = problemAt(c.pose, c.zones, area);
    const std::optional<double> loiter = problem.loiterRoll(
        0, c.pose, Eigen::Vector2d(std::cos(c.pose.heading), std::sin(c.pose.heading)));
    if (!loiter) continue;
    ++checked;
    UavPose pose = c.pose;
    for (int step = 0; step < 30; ++step) {  // into the circle and round it
      pose = model.propagate(pose, model.rollTowards(pose.roll, *loiter), kStep);
      const GeolocationPrediction next = problemAt(pose, c.zones, area);
      ASSERT_TRUE(
          next.loiterRoll(0, pose, Eigen::Vector2d(std::cos(pose.heading), std::sin(pose.heading))))
          << "instance " << instance << " step " << step;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST(SafeManoeuvre, BringsAUavFromOutsideTheAreaBackAndLoitersInside) {
  const WorkingArea area = square(700.0);
  const UavModel model(gentleUav());
  const double radius = gentleUav().speed / std::abs(model.turnRate(gentleUav().bank_limit));
  std::mt19937_64 random(20);
  std::uniform_real_distribution<double> out(10.0, 800.0), along(-700.0, 700.0), angle(-kPi, kPi);
  for (int instance = 0; instance < 200; ++instance) {
    const double beyond = out(random);
    UavPose pose{area.max_corner.x() + beyond, along(random), 400.0, angle(random), 0.0};
    if (instance % 2 == 1) std::swap(pose.x, pose.y);  // north of the area
    const GeolocationPrediction problem = problemAt(pose, {}, area);
    const std::optional<std::vector<double>> rolls = problem.safeManoeuvre(0, 400);
    ASSERT_TRUE(rolls) << "instance " << instance;
    ASSERT_EQ(rolls->size(), 400u);
    bool back = false;
    int outside = 0;
    double farthest = 0.0;
    for (double roll : *rolls) {
      ASSERT_TRUE(model.admissible(pose, roll));
      pose = model.propagate(pose, roll, kStep);
      const Eigen::Vector2d position(pose.x, pose.y);
      farthest = std::max(farthest, area.distanceOutside(position));
      if (area.contains(position)) back = true;
      if (!area.contains(position)) {
        ASSERT_FALSE(back) << "instance " << instance << ": left the area again";
        ++outside;
      }
    }
    EXPECT_TRUE(back);
    // The shortest return: at worst half a turn, the way back, a roll-in.
    const double step = gentleUav().speed * kStep;
    EXPECT_LE(outside * step, beyond + kPi * radius + 2.0 * radius + 3.0 * step)
        << "instance " << instance;
    EXPECT_LE(farthest, beyond + 2.0 * radius + 2.0 * step);
    // It ends circling: the last 100 rolls are one turning roll.
    EXPECT_NE(rolls->back(), 0.0);
    EXPECT_TRUE(std::all_of(rolls->end() - 100, rolls->end(),
                            [&](double roll) { return roll == rolls->back(); }));
  }
}

TEST(SafeManoeuvre, InsideIsTheLoiterWhenOneIsClearAndKeepsClearOtherwise) {
  const WorkingArea area = square(700.0);
  const UavModel model(gentleUav());
  std::mt19937_64 random(21);
  int loiters = 0, longer = 0;
  for (int instance = 0; instance < 300; ++instance) {
    const RandomCase c = randomCase(random, area);
    const GeolocationPrediction problem = problemAt(c.pose, c.zones, area);
    const std::optional<double> loiter = problem.loiterRoll(
        0, c.pose, Eigen::Vector2d(std::cos(c.pose.heading), std::sin(c.pose.heading)));
    const std::optional<std::vector<double>> rolls = problem.safeManoeuvre(0, 200);
    if (loiter) {
      ASSERT_TRUE(rolls);
      EXPECT_EQ(rolls->front(), model.rollTowards(c.pose.roll, *loiter));
      ++loiters;
    }
    if (!rolls) continue;
    if (!loiter) ++longer;
    EXPECT_GE(clearance(model, c.pose, *rolls, 0, c.zones, area), 0.0) << "instance " << instance;
  }
  EXPECT_GT(loiters, 100);
  EXPECT_GT(longer, 10);
}

TEST(EscapeManoeuvre, LeavesAZoneOverTheUavNoDeeperInsideTheAreaToAClearLoiter) {
  // A zone over the UAV (an estimate jumped), often near the edge, and two more elsewhere. What
  // the escape flies, sampled 16 times finer than the planner samples it: inside the area; in a
  // zone it starts a step in, no nearer the centre at the step's end; into no other zone; and
  // then the loiter it ends on, for a full turn, clear of everything.
  const WorkingArea area = square(700.0);
  const UavModel model(gentleUav());
  const double full_turn_steps =
      std::ceil(2.0 * kPi / (std::abs(model.turnRate(gentleUav().bank_limit)) * kStep)) + 1;
  std::mt19937_64 random(1818);
  std::uniform_real_distribution<double> near_edge(500.0, 690.0);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> radius(20.0, 120.0);
  std::uniform_int_distribution<int> option(0, 2);
  const double options[] = {0.0, degreesToRadians(-15.0), degreesToRadians(15.0)};
  int escapes = 0, none = 0;
  for (int instance = 0; instance < 400; ++instance) {
    const double along = angle(random);
    const UavPose pose{near_edge(random) * std::cos(along) /
                           std::max(std::abs(std::cos(along)), std::abs(std::sin(along))),
                       near_edge(random) * std::sin(along) /
                           std::max(std::abs(std::cos(along)), std::abs(std::sin(along))),
                       400.0, angle(random), options[option(random)]};
    if (!area.contains({pose.x, pose.y})) continue;
    std::vector<NoGoZone> zones;
    const double over = radius(random);
    const double offset = over * unit(random);
    const double bearing = angle(random);
    zones.push_back({TargetId(0),
                     Eigen::Vector2d(pose.x, pose.y) +
                         offset * Eigen::Vector2d(std::cos(bearing), std::sin(bearing)),
                     over});
    std::uniform_real_distribution<double> inside(-700.0, 700.0);
    for (int z = 1; z < 3; ++z) {
      NoGoZone zone{TargetId(z), Eigen::Vector2d(inside(random), inside(random)), radius(random)};
      if (!zone.contains({pose.x, pose.y})) zones.push_back(zone);
    }
    const GeolocationPrediction problem = problemAt(pose, zones, area);
    const std::optional<std::vector<double>> rolls = problem.escapeManoeuvre(0, 12);
    if (!rolls) {
      ++none;
      continue;
    }
    ++escapes;
    UavPose at = pose;
    for (std::size_t step = 0; step < rolls->size(); ++step) {
      const double roll = (*rolls)[step];
      ASSERT_TRUE(model.admissible(at, roll)) << "instance " << instance << " step " << step;
      const Eigen::Vector2d start(at.x, at.y);
      for (int s = 1; s <= kFlightSamples; ++s) {
        const UavPose sample = model.propagate(at, roll, kStep * s / kFlightSamples);
        const Eigen::Vector2d point(sample.x, sample.y);
        EXPECT_TRUE(area.contains(point)) << "instance " << instance << " step " << step;
        for (const NoGoZone& zone : zones) {
          if (zone.contains(start)) continue;
          EXPECT_FALSE(zone.contains(point)) << "instance " << instance << " step " << step;
        }
      }
      const UavPose end = model.propagate(at, roll, kStep);
      for (const NoGoZone& zone : zones) {
        if (!zone.contains(start)) continue;
        EXPECT_GE((Eigen::Vector2d(end.x, end.y) - zone.centre).norm(),
                  (start - zone.centre).norm())
            << "instance " << instance << " step " << step << " goes deeper";
      }
      at = end;
    }
    const std::vector<double> loiter{rolls->back()};
    EXPECT_NE(loiter.front(), 0.0) << "instance " << instance << ": ends rolled in";
    EXPECT_GE(clearance(model, at, loiter, static_cast<int>(full_turn_steps), zones, area), 0.0)
        << "instance " << instance;
  }
  // Both outcomes occur: an escape exists, and none does (a zone too big to leave in 8 steps).
  EXPECT_GT(escapes, 100);
  EXPECT_GT(none, 10);
}

}  // namespace
}  // namespace igmpc
