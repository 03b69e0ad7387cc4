// SPDX-License-Identifier: Apache-2.0
#include "igmpc/report/flown_arc.h"

#include <cmath>
#include <limits>
#include <string>

#include "igmpc/core/angles.h"
#include "igmpc/core/error.h"

namespace igmpc::report {
namespace {

void checkPose(const std::vector<double>& pose, const char* which) {
  if (pose.size() < 4) {
    throw InvalidArgument(std::string("FlownArc: the ") + which + " pose has " +
                          std::to_string(pose.size()) +
                          " numbers; expected (x, y, altitude, heading, ...)");
  }
}

bool finitePose(const std::vector<double>& pose) {
  return std::isfinite(pose[0]) && std::isfinite(pose[1]) && std::isfinite(pose[3]);
}

// sin(a x) / sin(a) for a in (-pi/2, pi/2], x in [0, 1]: the chord of a sub-arc over the chord of
// the arc; x as a -> 0.
double chordRatio(double a, double x) {
  if (std::abs(a) < 1e-9) return x;
  return std::sin(a * x) / std::sin(a);
}

}  // namespace

FlownArc FlownArc::between(const std::vector<double>& pose, const std::vector<double>& next) {
  checkPose(pose, "first");
  checkPose(next, "second");
  FlownArc arc;
  arc.start = Eigen::Vector2d(pose[0], pose[1]);
  arc.end = Eigen::Vector2d(next[0], next[1]);
  arc.swept = wrapAngle(next[3] - pose[3]);
  return arc;
}

Eigen::Vector2d FlownArc::pointAt(double fraction) const {
  if (fraction >= 1.0) return end;
  if (fraction <= 0.0) return start;
  const Eigen::Vector2d chord = end - start;
  const double half = swept / 2.0;
  const double direction = std::atan2(chord.y(), chord.x()) - half + fraction * half;
  const double length = chord.norm() * chordRatio(half, fraction);
  return start + length * Eigen::Vector2d(std::cos(direction), std::sin(direction));
}

double FlownArc::radius() const {
  const double half = std::abs(swept) / 2.0;
  if (half < 1e-12) return std::numeric_limits<double>::infinity();
  return (end - start).norm() / (2.0 * std::sin(half));
}

double FlownArc::startHeading() const {
  const Eigen::Vector2d chord = end - start;
  return std::atan2(chord.y(), chord.x()) - swept / 2.0;
}

std::vector<FlownArc> flownArcs(const std::vector<std::vector<double>>& poses) {
  std::vector<FlownArc> arcs;
  for (std::size_t k = 0; k + 1 < poses.size(); ++k) {
    const FlownArc arc = FlownArc::between(poses[k], poses[k + 1]);
    if (finitePose(poses[k]) && finitePose(poses[k + 1])) arcs.push_back(arc);
  }
  return arcs;
}

}  // namespace igmpc::report
